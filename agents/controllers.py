"""The built-in controllers, registered by name for the episode and batch runners.

* ``fusion``: the paper's method, ``delta = alpha*delta_l + beta*delta_f + lambda*delta_p`` (same for tau);
* ``ddpg``: the shipped policy alone (delta_l, tau_l);
* ``apf_tracking``: the two safety controllers without the policy (beta = lambda = 0.5);
* ``tracking``: path tracking alone (delta_p, tau_p);
* ``fusion_exact``: the fusion with the exact-geometry APF instead of the paper's sector sums;
* ``ddpg_multitrack`` / ``fusion_multitrack``: ``ddpg`` / ``fusion`` with the policy trained across
  generated tracks (``ddpg_multitrack.pt``); any of them takes ``--policy NAME`` (e.g. ``multitrack``);
* ``sumo``: SUMO's own driver models (registered in :mod:`cosim.registry`).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from agents.apf import PAPER_APF, APFParams, apf_exact, apf_paper
from agents.fusion import PAPER_WEIGHTS, FusionWeights, fuse
from agents.inference import CheckpointError, DDPGController, load_actor
from agents.tracking import PAPER_TRACKING, PathTrackingController
from cosim.control import NOTHING_EXTRA, Command, Controller, Requirements
from cosim.observation import observation_vector, sensors_for_layout
from cosim.registry import ControllerContext, register
from cosim.sensors import TorcsSensors

MPS_TO_KMH = 3.6
POLICY_DIR = Path(__file__).resolve().parent / "policies"
DEFAULT_POLICY = POLICY_DIR / "ddpg_oval.pt"
MULTITRACK_POLICY = POLICY_DIR / "ddpg_multitrack.pt"


def policy_file(name_or_path: str | Path | None) -> Path:
    """A checkpoint path, or a shipped policy by name: ``multitrack`` or ``ddpg_multitrack`` ->
    ``agents/policies/ddpg_multitrack.pt`` (None: the paper's ``ddpg_oval.pt``)."""
    if not name_or_path:
        return DEFAULT_POLICY
    text = str(name_or_path)
    if "/" not in text and "\\" not in text and not text.endswith(".pt"):
        stem = text if text.startswith("ddpg_") else f"ddpg_{text}"
        if (POLICY_DIR / f"{stem}.pt").is_file() and not Path(text).exists():
            return POLICY_DIR / f"{stem}.pt"
    return Path(text)


def load_policy(path: str | Path | None = None) -> DDPGController:
    """The DDPG controller of a checkpoint or a shipped policy's name (default: the paper's policy,
    ``ddpg_oval.pt``), its observation built to match.

    The sensors come from the checkpoint's ``obs_layout`` (e.g. focus rays when it lists ``focus_0..4``),
    and the controller requires exactly those, so the world measures them. The weights come from the
    checkpoint's numpy sidecar when it matches (no torch import; see :mod:`agents.inference`).
    """
    path = policy_file(path)
    if not path.exists():
        raise CheckpointError(f"{path}: no such checkpoint (train one with `cosim train`, or pass --policy)")
    if path.is_dir():
        raise CheckpointError(f"{path}: is a directory, not a checkpoint file")
    try:
        policy, meta = load_actor(path)
    except CheckpointError as exc:
        raise CheckpointError(_short_reason(path, str(exc))) from None
    try:
        sensors = sensors_for_layout(meta.obs_layout)
    except ValueError as exc:
        raise CheckpointError(f"{path}: obs_layout: {exc}") from None

    def obs_fn(s: TorcsSensors):  # noqa: ANN202 - numpy array
        return observation_vector(s, sensors)

    return DDPGController(policy, obs_fn, Requirements(sensors=sensors, policy_path=str(path)))


_TORCH_ZIP_MAGIC = b"PK\x03\x04"  # torch.save writes a zip archive
_PICKLE_MAGIC = b"\x80"  # the legacy (pre-zip) torch.save format starts with a pickle protocol byte


def _short_reason(path: Path, msg: str) -> str:
    """One short line for an unreadable checkpoint (torch's own messages run to several sentences)."""
    if "cannot read checkpoint" not in msg:
        return msg
    try:
        with path.open("rb") as fh:
            head = fh.read(4)
    except OSError:
        head = b""
    if not (head.startswith(_TORCH_ZIP_MAGIC) or head.startswith(_PICKLE_MAGIC)):
        return f"{path}: not a PyTorch checkpoint (no torch.save header; {path.stat().st_size} bytes)"
    cut = msg.find(". ", msg.find("cannot read checkpoint"))
    return msg[: cut + 1] if 0 < cut < 400 else msg[:400]


def tracking_for(ctx: ControllerContext) -> PathTrackingController:
    """Path tracking cruising at the context's target speed; it slows by the target per unit of steer."""
    target = ctx.target_speed_mps * MPS_TO_KMH
    return PathTrackingController(replace(PAPER_TRACKING, target_speed_kmh=target, steer_slowdown_kmh=target))


class FusionController:
    """The fused controller: the policy, the APF and path tracking blended with weights (alpha, beta, lambda).

    Every term is kept in the command's components (the paper's Figure 5). With ``authors_throttle`` the
    path-tracking speed rule integrates from the fused command actually applied, as in the authors' code
    (used by ``fusion``); without it tau_p integrates its own previous value (used by ``apf_tracking``,
    where feeding back a command half made of tau_p would let the throttle decay towards zero).
    ``exact_apf`` swaps the paper's sector sums for the exact-geometry APF (true bearing, body-to-body gap,
    a 50 m cut-off): see :func:`agents.apf.apf_exact`.
    """

    def __init__(self, name: str, policy: DDPGController | None, tracking: PathTrackingController,
                 weights: FusionWeights, apf: APFParams = PAPER_APF, authors_throttle: bool = True,
                 exact_apf: bool = False) -> None:
        self.name, self.policy, self.tracking, self.weights, self.apf = name, policy, tracking, weights, apf
        self.authors_throttle = authors_throttle
        self.exact_apf = exact_apf
        if policy is None and weights.alpha != 0.0:
            raise ValueError("a fusion without a policy needs alpha = 0")
        self.requirements = policy.requirements if policy is not None else NOTHING_EXTRA

    def reset(self, seed: int | None = None) -> None:
        self.tracking.reset(seed)
        if self.policy is not None:
            self.policy.reset(seed)

    def act(self, sensors: TorcsSensors) -> Command:
        if self.policy is not None:
            lc = self.policy.act(sensors).components
            delta_l, tau_l, bad_obs = lc["delta_l"], lc["tau_l"], lc.get("invalid_obs", 0.0)
        else:
            delta_l, tau_l, bad_obs = 0.0, 0.0, 0.0
        if self.exact_apf:
            near = np.asarray(sensors.nearby, dtype=float).reshape(-1, 3)
            f = apf_exact(near[:, :2], near[:, 2], self.apf)
        else:
            f = apf_paper(sensors.opponents, self.apf)
        p = self.tracking.act(sensors)
        cmd = fuse(delta_l, tau_l, f.delta_f, f.tau_f, p.components["delta_p"], p.components["tau_p"], self.weights)
        if self.authors_throttle:
            self.tracking.observe_applied(cmd.steer, cmd.accel)
        comps = dict(cmd.components)
        comps["invalid_input"] = max(comps.get("invalid_input", 0.0), bad_obs, float(f.invalid),
                                     p.components.get("invalid_input", 0.0))
        comps["apf_vehicles"] = float(f.n_vehicles)
        return Command(cmd.steer, cmd.accel, comps)


@register("fusion", "the paper's method: DDPG + APF + path tracking, alpha=0.4 beta=0.3 lambda=0.3")
def make_fusion(ctx: ControllerContext) -> Controller:
    return FusionController("fusion", load_policy(ctx.policy_path), tracking_for(ctx), PAPER_WEIGHTS)


@register("fusion_exact", "the fusion with the exact-geometry APF (true bearings, body gaps, 50 m cut-off)")
def make_fusion_exact(ctx: ControllerContext) -> Controller:
    return FusionController(
        "fusion_exact", load_policy(ctx.policy_path), tracking_for(ctx), PAPER_WEIGHTS, exact_apf=True
    )


@register("ddpg", "the shipped DDPG policy alone")
def make_ddpg(ctx: ControllerContext) -> Controller:
    return load_policy(ctx.policy_path)


@register("ddpg_multitrack", "the DDPG policy trained across generated tracks (ddpg_multitrack.pt) alone")
def make_ddpg_multitrack(ctx: ControllerContext) -> Controller:
    return load_policy(ctx.policy_path or MULTITRACK_POLICY)


@register("fusion_multitrack", "the paper's fusion with the multi-track policy (ddpg_multitrack.pt)")
def make_fusion_multitrack(ctx: ControllerContext) -> Controller:
    return FusionController("fusion_multitrack", load_policy(ctx.policy_path or MULTITRACK_POLICY),
                            tracking_for(ctx), PAPER_WEIGHTS)


@register("apf_tracking", "APF + path tracking without the policy (beta = lambda = 0.5)")
def make_apf_tracking(ctx: ControllerContext) -> Controller:
    return FusionController(
        "apf_tracking", None, tracking_for(ctx), FusionWeights(0.0, 0.5, 0.5), authors_throttle=False
    )


@register("tracking", "the paper's path-tracking controller alone (delta_p, tau_p)")
def make_tracking(ctx: ControllerContext) -> Controller:
    return tracking_for(ctx)
