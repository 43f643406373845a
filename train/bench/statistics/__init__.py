"""The benchmark's statistics: from per-episode results and curves to intervals and verdicts.

- ``curves``: moving averages, the episode a training curve is stable from, bands over seeds;
- ``inference``: the two-level bootstrap over seeds and worlds, paired differences, probability
  of improvement, performance profiles (descriptive), claims, verdicts and Holm's correction;
- ``permutation``: the tests the verdicts use: exact permutation tests over seed labels,
  bootstrap-t intervals, TOST, Welch's t, and each claim's own random stream (``claim_rng``);
- ``twolevel``: a suite metric's difference, seeds x worlds crossed, worlds paired;
- ``family``: the claims named in advance, their tests, Holm over every preset compared;
- ``calibration``: simulated benchmarks with a known answer (false positives, coverage);
- ``comparable``: episode metrics compared over comparable episodes (all, or the worlds both
  methods solve);
- ``learning_speed``: steps and seconds to a validation-success level, the area under the
  validation curve, and the mean success over the early window (``early_success_auc``, the
  primary metric);
- ``section``: the report's verdicts, learning-speed and per-suite sections, drawn with them.

Scores over seeds of a single method (the interquartile mean and its bootstrap interval) are
:mod:`p3at_mj_train.stats`, which evaluation uses too.
"""
