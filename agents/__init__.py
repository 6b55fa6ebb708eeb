"""Controllers above the world: the DDPG policy, the artificial potential field, path tracking, their fusion,
the safe fusion and the baselines; training, export and tuning.

``agents`` depends on :mod:`cosim` and never the other way: :mod:`agents.plugin` registers the controllers,
the policy files and the ``train``, ``export-policy`` and ``tune`` commands through the ``cosim.plugins``
entry point.
"""
