"""The project's logs as the viewers see them: schemas, shipped layouts, time, CRCs.

Independent of ``p3at_mj.recording``: the logs are written by the project's own commands (an
evaluation, a training run with recorded episodes and validation) and read back with the
``mcap`` package alone. Each JSON schema is put through the rules of the viewers' JSON-schema
parser (``packages/mcap-support/src/parseJsonSchema.ts`` of Lichtblick and of Foxglove Studio,
which throw on the same inputs): a channel whose schema fails them is dropped by the viewer with
an alert. Every message path of the shipped layouts is resolved, in Foxglove's message-path
syntax, against the decoded messages of the log kind the layout is for.
"""

from __future__ import annotations

import json
import re
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from google.protobuf.json_format import MessageToDict
from mcap.reader import make_reader
from mcap.records import Schema
from mcap.stream_reader import StreamReader
from mcap_protobuf.decoder import DecoderFactory

DOCS = Path(__file__).resolve().parent.parent / "docs"
LAYOUTS = {"eval": DOCS / "foxglove-layout-eval.json", "train": DOCS / "foxglove-layout-train.json"}


class RejectedError(ValueError):
    """The viewers' parser throws on this schema."""


def viewer_datatypes(schema: dict[str, Any], root: str) -> dict[str, dict[str, tuple[str, bool]]]:
    """Message definitions the viewers derive from a JSON schema, or :class:`RejectedError`.

    Each type maps field name -> (type, is_array); a nested type's name is ``parent.field``.
    The rules are those of ``parseJsonSchema.ts``: an object needs ``"type": "object"`` and
    ``properties`` (``Object.entries(undefined)`` throws), a field needs a ``oneOf`` of numeric
    constants or a ``type`` among boolean, string (plain or base64), number, integer, object and
    array; an array needs ``items`` with one of those types (no ``contentEncoding`` on strings).
    """
    datatypes: dict[str, dict[str, tuple[str, bool]]] = {}
    scalar = {"boolean": "bool", "string": "string", "number": "float64", "integer": "float64"}

    def add(node: dict[str, Any], name: str) -> None:
        if node.get("type") != "object":
            raise RejectedError(f'expected "type": "object" for {name}, got {node.get("type")!r}')
        properties = node.get("properties")
        if not isinstance(properties, dict):
            raise RejectedError(f"{name}: an object without properties")
        fields: dict[str, tuple[str, bool]] = {}
        for field, spec in properties.items():
            where = f"{name}.{field}"
            if not isinstance(spec, dict):
                raise RejectedError(f"{where}: not a schema")
            if isinstance(spec.get("oneOf"), list):
                if not all(isinstance(a.get("const"), (int, float)) for a in spec["oneOf"]):
                    raise RejectedError(f"{where}: oneOf alternatives must have number values")
                fields[field] = ("uint32", False)
                continue
            kind = spec.get("type")
            if not isinstance(kind, str):  # a list of types or none: the switch's default
                raise RejectedError(f"{where}: unsupported type {kind!r}")
            if kind == "string" and spec.get("contentEncoding") not in (None, "base64"):
                raise RejectedError(f"{where}: unsupported contentEncoding")
            if kind in scalar:
                base64 = kind == "string" and spec.get("contentEncoding") == "base64"
                fields[field] = ("uint8", True) if base64 else (scalar[kind], False)
            elif kind == "object":
                add(spec, where)
                fields[field] = (where, False)
            elif kind == "array":
                items = spec.get("items")
                if not isinstance(items, dict):
                    raise RejectedError(f"{where}: an array without items")
                item = items.get("type")
                if not isinstance(item, str):
                    raise RejectedError(f"{where}: unsupported type {item!r} for array item")
                if item == "object":
                    add(items, where)
                    fields[field] = (where, True)
                elif item in scalar and items.get("contentEncoding") is None:
                    fields[field] = (scalar[item], True)
                else:
                    raise RejectedError(f"{where}: unsupported type {item!r} for array item")
            else:
                raise RejectedError(f"{where}: unsupported type {kind!r}")
        datatypes[name] = fields

    add(schema, root)
    return datatypes


def test_the_rules_reject_what_the_viewers_reject():
    ok = {"type": "object", "properties": {"a": {"type": "number"}}}
    assert viewer_datatypes(ok, "T") == {"T": {"a": ("float64", False)}}
    bad = [
        {"type": "object", "properties": {"action": {"description": "no type"}}},
        {"type": "object", "properties": {"m": {"type": "object", "additionalProperties": {}}}},
        {"type": "object", "properties": {"q": {"type": "array"}}},
        {"type": "object", "properties": {"n": {"type": ["number", "null"]}}},
        {"type": "object", "properties": {"z": {"type": "null"}}},
    ]
    for schema in bad:
        with pytest.raises(RejectedError):
            viewer_datatypes(schema, "T")


# ------------------------------------------------------------------------------- the logs


@pytest.fixture(scope="module")
def logs(tmp_path_factory) -> dict[str, Path]:
    """An evaluation log and a training log, written by the project's commands."""
    from test_train_loop import tiny

    from p3at_mj.cli import main
    from p3at_mj_train.loop import train

    root = tmp_path_factory.mktemp("logs")
    eval_log = root / "eval.mcap"
    args = ["eval", "apf", "--suite", "test-easy", "--episodes", "3", "--mcap", str(eval_log)]
    assert main([*args, "--out", str(root / "metrics.json")]) == 0
    cfg = tiny(total_steps=400, val_every=200, checkpoint_every=400, record_every=2)
    train(cfg, root / "run", progress=False, actor=False)
    return {"eval": eval_log, "train": root / "run" / "train.mcap"}


def decoded(path: Path) -> dict[str, Any]:
    """Channels, schemas and every message of a file, decoded as the viewer would."""
    proto = DecoderFactory()
    with path.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        assert summary is not None, f"{path} has no summary section"
        messages: dict[str, list[tuple[int, Any]]] = defaultdict(list)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            if channel.message_encoding == "json":
                value = json.loads(message.data)
            else:
                decode = proto.decoder_for(channel.message_encoding, schema)
                assert decode is not None, channel.topic
                value = MessageToDict(decode(message.data), preserving_proto_field_name=True)
            messages[channel.topic].append((message.log_time, value))
    return {"summary": summary, "messages": messages}


@pytest.fixture(scope="module")
def contents(logs) -> dict[str, dict[str, Any]]:
    return {kind: decoded(path) for kind, path in logs.items()}


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_json_schemas_pass_the_viewers_parser(contents, kind):
    summary = contents[kind]["summary"]
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        assert schema.encoding in ("protobuf", "jsonschema"), channel.topic
        if schema.encoding == "jsonschema":
            assert channel.message_encoding == "json"
            viewer_datatypes(json.loads(schema.data), schema.name)


def _check_value(value: Any, kind: tuple[str, bool], datatypes: dict, where: str) -> None:
    name, is_array = kind
    values = value if is_array else [value]
    assert isinstance(values, list), f"{where}: declared an array, got {value!r}"
    for v in values:
        if v is None:
            assert name == "float64", f"{where}: null for a {name}"  # a NaN written as null
        elif name == "bool":
            assert isinstance(v, bool), f"{where}: {v!r}"
        elif name == "float64":
            assert isinstance(v, (int, float)) and not isinstance(v, bool), f"{where}: {v!r}"
        elif name == "string":
            assert isinstance(v, str), f"{where}: {v!r}"
        else:
            _check_object(v, datatypes, name, where)


def _check_object(value: Any, datatypes: dict, name: str, where: str) -> None:
    assert isinstance(value, dict), f"{where}: {value!r}"
    fields = datatypes[name]
    undeclared = set(value) - set(fields)
    assert not undeclared, f"{where}: fields {sorted(undeclared)} are not in the schema"
    for key, v in value.items():
        _check_value(v, fields[key], datatypes, f"{where}.{key}")


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_every_json_field_is_declared_with_its_type(contents, kind):
    summary, messages = contents[kind]["summary"], contents[kind]["messages"]
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        if schema.encoding != "jsonschema":
            continue
        datatypes = viewer_datatypes(json.loads(schema.data), schema.name)
        for _, value in messages[channel.topic]:
            _check_object(value, datatypes, schema.name, channel.topic)


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_one_schema_record_per_schema_and_no_empty_channel(logs, contents, kind):
    records: dict[int, Schema] = {}
    with logs[kind].open("rb") as f:
        for record in StreamReader(f).records:
            if isinstance(record, Schema):
                records.setdefault(record.id, record)
    names = Counter(s.name for s in records.values())
    assert all(n == 1 for n in names.values()), names
    summary = contents[kind]["summary"]
    counts = summary.statistics.channel_message_counts
    empty = [c.topic for c in summary.channels.values() if counts.get(c.id, 0) == 0]
    assert not empty
    topics = {c.topic for c in summary.channels.values()}
    if kind == "eval":
        assert not topics & {"/train", "/validation"}
    else:
        assert {"/train", "/validation", "/step", "/tf", "/lidar"} <= topics


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_crc_and_index_agree_with_the_data(logs, kind):
    with logs[kind].open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        indexed = sum(1 for _ in reader.iter_messages(log_time_order=True))
        total = reader.get_summary().statistics.message_count
    with logs[kind].open("rb") as f:
        streamed = sum(1 for _, _, _ in make_reader(f).iter_messages(log_time_order=False))
    assert indexed == streamed == total > 0


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_no_frame_has_two_poses_at_one_time(contents, kind):
    by_frame: dict[str, list[int]] = defaultdict(list)
    for t, tf in contents[kind]["messages"]["/tf"]:
        by_frame[tf["child_frame_id"]].append(t)
    assert by_frame["base_link"]
    for frame, times in by_frame.items():
        assert np.all(np.diff(times) > 0), frame
    every = [t for topic in contents[kind]["messages"].values() for t, _ in topic]
    assert len(every) > 0


# ------------------------------------------------------------------------------- layouts

_PATH = re.compile(r"(/[A-Za-z0-9_/]+)((?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*)")
_PART = re.compile(r"\.([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]")


def parse_message_path(path: str) -> tuple[str, list[str | int]]:
    """Topic and accessors of a message path (``/topic.field.sub[0]``); other syntax fails."""
    match = _PATH.fullmatch(path)
    assert match, f"message path {path!r} uses syntax this test does not resolve"
    parts: list[str | int] = [
        name if name else int(index) for name, index in _PART.findall(match.group(2))
    ]
    return match.group(1), parts


def resolve(value: Any, parts: list[str | int]) -> Any:
    for part in parts:
        if isinstance(part, int):
            if not isinstance(value, list) or part >= len(value):
                return None
        elif not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return value


def panels(layout: dict[str, Any]) -> list[str]:
    def leaves(node: Any) -> list[str]:
        if isinstance(node, str):
            return [node]
        assert 0 < node["splitPercentage"] < 100 and node["direction"] in ("row", "column")
        return leaves(node["first"]) + leaves(node["second"])

    return leaves(layout["layout"])


def _schema_fields(contents: dict[str, Any], topic: str) -> dict:
    summary = contents["summary"]
    channel = next(c for c in summary.channels.values() if c.topic == topic)
    schema = summary.schemas[channel.schema_id]
    return viewer_datatypes(json.loads(schema.data), schema.name), schema.name


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_every_plotted_path_yields_numbers(contents, kind):
    layout = json.loads(LAYOUTS[kind].read_text())
    messages = contents[kind]["messages"]
    plotted = 0
    for pid in panels(layout):
        for entry in layout["configById"][pid].get("paths", []):
            topic, parts = parse_message_path(entry["value"])
            assert topic in messages, f"{LAYOUTS[kind].name}: {entry['value']}: no {topic}"
            values = [resolve(v, parts) for _, v in messages[topic]]
            numbers = [v for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
            assert numbers, f"{LAYOUTS[kind].name}: {entry['value']} yields no number"
            datatypes, name = _schema_fields(contents[kind], topic)
            for part in parts:  # the path is offered by the viewer's path completion too
                field, _ = datatypes[name][part]
                name = field
            assert name == "float64", entry["value"]
            plotted += 1
    assert plotted >= 3


@pytest.mark.parametrize("kind", ["eval", "train"])
def test_panels_have_titles_and_topics_with_data(contents, kind):
    layout = json.loads(LAYOUTS[kind].read_text())
    configs = layout["configById"]
    ids = panels(layout)
    assert sorted(ids) == sorted(configs)
    messages = contents[kind]["messages"]
    schemas = {
        c.topic: contents[kind]["summary"].schemas[c.schema_id].name
        for c in contents[kind]["summary"].channels.values()
    }
    for pid in ids:
        config = configs[pid]
        assert "title" not in config, pid
        assert config["foxglovePanelTitle"] == config["lichtblickPanelTitle"] != "", pid
        kind_of_panel = pid.split("!")[0]
        if kind_of_panel == "RawMessages":
            topic, parts = parse_message_path(config["topicPath"])
            assert any(resolve(v, parts) is not None for _, v in messages[topic]), pid
        elif kind_of_panel == "RosOut":
            assert schemas[config["topicToRender"]] == "foxglove.Log"
            assert messages[config["topicToRender"]]
        elif kind_of_panel == "3D":
            check_no_frame_named(config, messages)
            for topic, settings in config["topics"].items():
                assert messages[topic], f"{pid}: {topic} has no message"
                if schemas[topic] == "foxglove.LaserScan":
                    check_scan_colour(settings, config["scene"]["backgroundColor"], messages[topic])
        else:
            assert kind_of_panel == "Plot", pid


# The frames the 3D panel follows when its settings name none, in order of preference
# (``DEFAULT_FRAME_IDS`` of ``TransformTree.getDefaultFollowFrameId`` in Lichtblick and in
# Foxglove Studio's ``panels/ThreeDeeRender/transforms/TransformTree.ts``).
VIEWER_DEFAULT_FRAMES = ("base_link", "odom", "map", "earth")


def check_no_frame_named(config: dict[str, Any], messages: dict[str, list]) -> None:
    """The 3D panel's settings name no coordinate frame, and it follows ``base_link`` anyway.

    A frame named in the settings (the display frame ``followTf``, a grid layer's ``frameId``)
    is checked by the panel on every frame it draws, also before the player has handed it the
    log's first message; each such check logs an entry ("Frame base_link not found", "Missing
    transform from frame <world> to frame <(none)>") in the panel's log list on every opening of
    the log. Without ``followTf`` the panel follows the first of its preferred frames the log has,
    which must be ``base_link``; the floor's grid is drawn by the log (``/world``, entity
    ``grid`` in ``world``) instead of a grid layer.
    """
    assert "followTf" not in config
    assert config.get("followMode") == "follow-position"
    assert not config.get("layers"), "a layer is drawn in a frame the panel does not yet have"
    frames = {tf["parent_frame_id"] for _, tf in messages["/tf"]}
    frames |= {tf["child_frame_id"] for _, tf in messages["/tf"]}
    assert next(f for f in VIEWER_DEFAULT_FRAMES if f in frames) == "base_link"
    grids = [
        entity
        for _, update in messages["/world"]
        for entity in update.get("entities", [])
        if entity["id"] == "grid"
    ]
    assert grids and all(g["frame_id"] == "world" and g["lines"] for g in grids)


def _rgb(hex_colour: str) -> np.ndarray:
    digits = hex_colour.lstrip("#")
    return np.array([int(digits[i : i + 2], 16) for i in (0, 2, 4)]) / 255.0


def check_scan_colour(settings: dict[str, Any], background: str, scans: list) -> None:
    """A LaserScan's colour as the 3D panel picks it (``LaserScans.ts``).

    Without ``colorField`` the panel colours by intensity with a colormap; our scans have no
    intensities, so every point would get the colormap's lowest colour. The settings must name
    a field the scan has and a flat colour that stands out from the background.
    """
    assert settings.get("visible", True)
    assert settings.get("colorField") in ("range", "intensity")
    if settings["colorField"] == "intensity":
        assert any(s.get("intensities") for _, s in scans)
    assert settings.get("colorMode") == "flat"
    colour = settings["flatColor"]
    assert len(colour.lstrip("#")) == 8 and colour[-2:].lower() == "ff"  # opaque
    assert np.abs(_rgb(colour) - _rgb(background)).max() > 0.5
    assert settings.get("pointSize", 2) >= 3
