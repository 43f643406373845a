"""The benchmark's statistics: from per-episode results and curves to intervals and verdicts.

- ``curves``: moving averages, the episode a training curve is stable from, bands over seeds;
- ``inference``: the two-level bootstrap over seeds and worlds, paired differences, probability
  of improvement, performance profiles, and verdicts with Holm's correction;
- ``comparable``: episode metrics compared over comparable episodes (all, or the worlds both
  methods solve);
- ``learning_speed``: steps and seconds to a validation-success level, and the area under the
  validation curve (the primary metric);
- ``section``: the report's verdicts, learning-speed and per-suite sections, drawn with them.

Scores over seeds of a single method (the interquartile mean and its bootstrap interval) are
:mod:`p3at_mj_train.stats`, which evaluation uses too.
"""
