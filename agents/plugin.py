"""The ``agents`` plugin of the world (entry point ``cosim.plugins: agents``): registers what this package
provides to :mod:`cosim`: the built-in controllers and presets, the policy files, and the ``train``,
``export-policy`` and ``tune`` subcommands. The world never imports ``agents``; it calls :func:`register`."""

from __future__ import annotations

from pathlib import Path

from cosim import plugins


def _policy_companions(checkpoint: Path) -> list[Path]:
    from agents.inference import sidecar_path

    side = sidecar_path(checkpoint)
    return [side] if side != checkpoint else []


def register() -> None:
    """Register the built-in controllers (they register on import), the policy files and the subcommands."""
    from agents import controllers, idm_stanley, safe_controllers  # noqa: F401 - registered on import

    plugins.set_policy_files(plugins.PolicyFiles(controllers.DEFAULT_POLICY, _policy_companions))
    plugins.add_command("train", "train the DDPG policy on an empty looped track", "agents.train:add_train_command")
    plugins.add_command("export-policy", "write the numpy sidecar (NAME.npz) of DDPG checkpoints (NAME.pt), so "
                        "runs and batch workers drive without torch", "agents.inference:add_export_command")
    plugins.add_command("tune", "calibrate fusion_safe's weights and safety parameters with Optuna",
                        "agents.tune:add_tune_command")
