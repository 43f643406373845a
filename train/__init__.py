"""Learning code, the only package of the project that imports torch.

The folder ``train/`` is installed as the package ``p3at_mj_train``. Training and evaluation:

- ``config``: :class:`~p3at_mj_train.config.TrainConfig`, its field docstrings and the presets;
- ``envs``: the envs and world pools of a configuration;
- ``dqn``: one DQN learner for both the classic and improved methods;
- ``network``: the Q-network, its numpy backend and Adam;
- ``replay``: the replay buffer with n-step returns;
- ``loop``: the training loop (:class:`~p3at_mj_train.loop.Trainer`);
- ``runner``: the one interface the loop steps its env through, and its in-process runner;
- ``actor``: the other runner: the training env in a second process;
- ``idle_work``: what the actor does in time nobody else wants (worlds built ahead at idle
  priority, the APF terms of the next state), behind one option;
- ``run_files``: a run's ``curves.csv`` and ``validation.csv``, and what a resume reads back;
- ``signals``: Ctrl-C and SIGTERM as a flag the loop checks;
- ``checkpoint``: what ``last.pt`` and ``best.pt`` hold;
- ``evaluate``: a policy on a suite, to ``metrics.json``;
- ``baselines``: the planners (APF, DWA, the map-aware ceiling) evaluation and the benchmark drive;
- ``barn``: the BARN score of an episode;
- ``stats``: scores over runs (interquartile mean, bootstrap interval);
- ``provenance``: where a result came from (code, package versions, hardware);
- ``cli``: the ``p3at train`` and ``p3at eval`` commands and the configuration flags.

The benchmark (``p3at bench``) is the subpackage ``bench`` (:mod:`p3at_mj_train.bench`): jobs,
runners, statistics, report, figures and its command line.
"""
