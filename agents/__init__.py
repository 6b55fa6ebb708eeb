"""Controllers: DDPG policy, artificial potential field, path tracking, their fusion, baselines."""
