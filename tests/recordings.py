"""A small recording to test the recording modules with: worlds, steps and readers."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

from p3at_mj.recording import Recorder
from p3at_mj.worlds.world import Obstacle, World, WorldConfig

CONCAVE = ((0.0, 0.0), (1.2, 0.0), (1.2, 1.0), (0.6, 0.4), (0.0, 1.0))  # a "U"-ish notch
PROTO_TOPICS = {
    "/tf": "foxglove.FrameTransform",
    "/lidar": "foxglove.LaserScan",
    "/world": "foxglove.SceneUpdate",
    "/path": "foxglove.SceneUpdate",
    "/rays": "foxglove.SceneUpdate",
    "/episode": "foxglove.Log",
}


def make_world(wid: str = "test-0001", shift: float = 0.0) -> World:
    obstacles = [
        Obstacle("box", 3.0 + shift, 3.0, 0.3, 0.6, (0.5, 0.3)),
        Obstacle("cylinder", 6.0, 6.0 + shift, 0.0, 0.6, (0.4,)),
        Obstacle("polygon", 5.0, 2.0, 0.2, 0.6, (), CONCAVE),
        Obstacle("box", 2.0, 8.0, 0.0, 0.6, (1.5, 0.05), role="wall"),
    ]
    return World(
        id=wid,
        seed=7,
        config=WorldConfig(),
        arena=(0.0, 0.0, 10.0, 10.0),
        obstacles=obstacles,
        start=(1.0, 1.0, 0.25),
        goal=(9.0, 9.0),
        reference_path=[(1.0, 1.0), (4.5, 5.0), (9.0, 9.0)],
        reference_length=11.3,
    )


def pose_at(i: int) -> tuple[float, float, float]:
    return (1.0 + 0.05 * i, 1.0 + 0.3 * math.sin(0.1 * i), 0.25 + 0.02 * i)


def ranges_at(i: int) -> np.ndarray:
    return 0.5 + 0.1 * np.arange(9) + 0.01 * i


def info_at(i: int) -> dict:
    return {
        "action": i % 5,
        "reward": 0.5,
        "reward_terms": {"goal": 0.0, "approach": np.float32(0.5)},
        "r_ate": 0.25,
        "q_values": np.arange(5, dtype=np.float32) + i,
        "epsilon": np.float64(0.1),
        "weird": float("nan"),
    }


EPISODES = [
    ("test-0001", 25, "success"),
    ("test-0001", 13, "collision"),
    ("test-0002", 30, "timeout"),
]


def record(path: Path, **kwargs) -> tuple[Recorder, list]:
    kwargs.setdefault("time_origin_ns", 0)  # simulated time from 0: times the tests can state
    worlds = {"test-0001": make_world("test-0001"), "test-0002": make_world("test-0002", 0.5)}
    summaries = []
    with Recorder(
        path,
        metadata={"config": {"lr": 0.001, "layers": [64, 64]}, "seed": "3", "git_commit": "abc123"},
        **kwargs,
    ) as rec:
        for k, (wid, steps, outcome) in enumerate(EPISODES):
            rec.begin_episode(worlds[wid], k)
            for i in range(steps):
                rec.log_step(pose_at(i), ranges_at(i), info_at(i))
            summaries.append(rec.end_episode(outcome, steps, 0.5 * steps))
            rec.log_train({"loss": 0.1 * k, "success_rate": 0.5, "episode_reward": 0.5 * steps})
    return rec, summaries


class JsonDecoderFactory(McapDecoderFactory):
    def decoder_for(self, message_encoding, schema):
        return json.loads if message_encoding == "json" else None


def messages(path: Path, topics=None):
    """Every message in file order: (topic, mcap message, decoded protobuf or JSON)."""
    factories = [DecoderFactory(), JsonDecoderFactory()]
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=factories, validate_crcs=True)
        return [
            (channel.topic, message, decoded)
            for _, channel, message, decoded in reader.iter_decoded_messages(
                topics=topics, log_time_order=False
            )
        ]


def raw_messages(path: Path, topic: str):
    with path.open("rb") as f:
        reader = make_reader(f)
        return [m for _, _, m in reader.iter_messages(topics=[topic], log_time_order=False)]
