"""The fidelity card: the simulated P3-AT's skid-steer physics checked against its anchors.

``p3at fidelity [--out docs/fidelity.md] [--fast]`` (:mod:`p3at_mj.fidelity.cli`) compiles
``assets/scene.xml``, runs the checks (:mod:`p3at_mj.fidelity.checks`, on the runs of
:mod:`p3at_mj.fidelity.drive` and the fits of :mod:`p3at_mj.fidelity.kinematics`) and writes the
card (:mod:`p3at_mj.fidelity.card`): one row per check with its anchor (a paper or a peer
simulator's bug report), pass band, measured value and verdict, and where the simulation departs
from a figure measured on the real robot, by how much and why.
"""
