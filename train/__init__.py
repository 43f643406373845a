"""Learning code, the only package of the project that imports torch.

``dqn`` (one DQN), ``config`` (its configuration and presets), ``loop`` (the training loop),
``evaluate`` (evaluation on a suite) and ``cli`` (the ``p3at train`` and ``p3at eval`` commands).
"""
