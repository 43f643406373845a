"""The benchmark: presets over seeds as jobs, run locally or on Ray, and the report they make.

``p3at bench`` trains every preset with every seed, evaluates each run beside the planners, and
writes a report of our numbers beside the paper's; ``p3at bench report`` writes it again from the
committed results. Its modules, in the order the data flows:

- ``jobs``: the job model (:class:`~p3at_mj_train.bench.jobs.Job`) and the plan of a benchmark;
- ``estimate``: how long the pending jobs will take, logged before they start;
- ``stages``: one job in a worker: train, evaluate on the suites, drive the paper world;
- ``runners``: where the jobs run: processes on this machine or Ray tasks;
- ``benchmark``: a whole benchmark (:func:`~p3at_mj_train.bench.benchmark.bench`);
- ``data``: the committed results a report is rebuilt from;
- ``statistics``: curves, the two-level bootstrap and verdicts, comparable episodes, learning
  speed, and the report's statistics section;
- ``report``: ``report.md`` and ``report.json`` (scores, one function per markdown section);
- ``figures``: the report's plots;
- ``cli``: ``p3at bench`` and ``p3at bench report``.
"""
