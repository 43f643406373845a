"""The generator's placer: which drawn pieces keep the gap rules, decided cheaply where bounds can.

A piece keeps the rules when its bounding box lies inside the arena, at least ``corridor_width``
from each arena wall (or touching it, for a barrier); when it lies at least ``clearance`` from the
start and the goal; and when its distance to every placed piece is either zero (they touch or
overlap) or at least ``corridor_width``. Distances are shapely's, between the pieces' footprints
(a cylinder is shapely's 64-gon, :func:`~p3at_mj.worlds.geometry.shapely_footprint`).

Most candidates are refused, and most pairs of pieces are far apart, so the exact measure is
bracketed first: every piece holds the disk of its inner radius about its centre and lies in the
disk of its outer radius (:class:`Disks`), so the distance between two pieces lies between that
of their outer disks (or of their bounding boxes, whichever is larger) and that of their inner
disks. A rule these brackets decide, with :data:`SLACK` to spare for rounding, is not measured;
the pairs and points they leave open are measured with shapely, the measure the rules are stated
in, all of a batch of candidates in one call. The verdicts are therefore those of measuring
everything (:meth:`Placer.measure_all`, which ``tests/test_worlds.py`` compares them with).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from numpy.typing import NDArray

from p3at_mj.worlds.geometry import local_outline, shapely_footprint, world_outline
from p3at_mj.worlds.world import Obstacle, WorldConfig

SLACK = 1e-7
"""Margin (m) by which a bracket must decide a rule, far above the rounding of the centres, radii
and outlines it is computed from (coordinates of tens of metres, to about 1e-14 m)."""

TOUCH = 1e-9
"""Distance (m) at or below which two pieces count as touching (the rules allow it)."""

NEAR = 1e-6
"""Slack (m) of the bounding-box test that picks the placed pieces a piece may come near."""

_INSCRIBED = math.cos(math.pi / 32)
"""Inradius over radius of shapely's 64-gon of a cylinder, with room to spare (32 sides)."""


@dataclass(frozen=True)
class Disks:
    """A piece's centre and the radii of the disks about it that it holds and lies in.

    Attributes:
        x: Centre x (m), the obstacle's position.
        y: Centre y (m).
        outer: The footprint lies within this distance of the centre.
        inner: The footprint holds the disk of this radius about the centre.
    """

    x: float
    y: float
    outer: float
    inner: float


def disks(obstacle: Obstacle) -> Disks:
    """The bracketing disks of an obstacle's footprint.

    A box holds the disk of its smaller half extent; a cylinder's 64-gon has its vertices on the
    circle; a polygon is star-shaped about its centre, so it holds the disk out to its boundary's
    nearest point.
    """
    if obstacle.kind == "cylinder":
        (r,) = obstacle.size
        return Disks(obstacle.x, obstacle.y, r, r * _INSCRIBED)
    if obstacle.kind == "box":
        hx, hy = obstacle.size
        return Disks(obstacle.x, obstacle.y, math.hypot(hx, hy), min(hx, hy))
    verts = obstacle.vertices
    outer = max(math.hypot(vx, vy) for vx, vy in verts)
    return Disks(obstacle.x, obstacle.y, outer, _inner_radius(verts))


def _inner_radius(verts: tuple[tuple[float, float], ...]) -> float:
    """Distance from the origin to the nearest edge of a closed polygon."""
    best = math.inf
    ax, ay = verts[-1]
    for bx, by in verts:
        dx, dy = bx - ax, by - ay
        t = min(max(-(ax * dx + ay * dy) / max(dx * dx + dy * dy, 1e-300), 0.0), 1.0)
        best = min(best, math.hypot(ax + t * dx, ay + t * dy))
        ax, ay = bx, by
    return best


@dataclass
class Judged:
    """The verdicts on a batch of candidates, and what placing a piece of one needs.

    Attributes:
        fits: Per candidate, whether it keeps the rules against what was placed when judged.
        placed: How many pieces were placed when the batch was judged.
        pieces: Per candidate, its pieces.
        rings: Per candidate, its pieces' :func:`disks`.
        outlines: Per piece (by candidate), its world outline (None for a cylinder or a refused
            candidate whose outline was never needed).
        rows: Per piece, its bounding box ``[x0, y0, x1, y1]`` (empty when never needed).
        shapes: Per piece, its shapely footprint when one was made.
    """

    fits: list[bool]
    placed: int
    pieces: list[list[Obstacle]]
    rings: list[list[Disks]]
    outlines: list[list[NDArray[np.float64] | None]] = field(default_factory=list)
    rows: list[list[list[float]]] = field(default_factory=list)
    shapes: list[list[shapely.Geometry | None]] = field(default_factory=list)


class Placer:
    """Accepts pieces that keep the gap rules against everything placed so far.

    Args:
        config: The generator configuration (``corridor_width``, ``clearance``).
        arena: The arena's bounds ``(xmin, ymin, xmax, ymax)``.
    """

    def __init__(self, config: WorldConfig, arena: tuple[float, float, float, float]) -> None:
        self.config = config
        self.arena = arena
        self.placed: list[Obstacle] = []
        self._outlines: list[NDArray[np.float64] | None] = []
        self._shapes: list[shapely.Geometry | None] = []  # made when first measured
        # per placed piece (x0, y0, -x1, -y1): a candidate box's distance from each placed box
        # along the axes is then one subtraction, (x0 - cx1, y0 - cy1, cx0 - x1, cy0 - y1)
        self.keys = np.empty((0, 4))
        self._disks = np.empty((0, 4))  # per placed piece: x, y, outer, inner
        self._boxes: list[int] = []  # the placed pieces that are boxes
        self._box_frames = np.empty((0, 6))  # per placed box: x, y, cos, sin, hx, hy
        self.point_xy: list[tuple[float, float]] = []
        self._points: list[shapely.Geometry] = []

    def protect(self, x: float, y: float) -> None:
        """Keep pieces at least ``clearance`` away from a point (the start, the goal)."""
        self.point_xy.append((x, y))
        self._points.append(shapely.points(x, y))

    def fits(self, pieces: list[Obstacle], may_touch_arena: bool = False) -> bool:
        """Whether the pieces keep the rules; if they do, they are placed.

        Args:
            pieces: The pieces of one candidate (a clutter obstacle, or a corridor's walls).
            may_touch_arena: The pieces may touch the arena walls (a barrier's).
        """
        judged = self.judge([pieces], may_touch_arena)
        if judged.fits[0]:
            self.place(judged, 0)
        return judged.fits[0]

    def judge(self, candidates: list[list[Obstacle]], may_touch_arena: bool = False) -> Judged:
        """The verdicts on candidates against what is placed now; nothing is placed.

        Args:
            candidates: Each candidate's pieces.
            may_touch_arena: The pieces may touch the arena walls.

        Returns:
            The verdicts, with the pieces' outlines, bounds and shapes for :meth:`place`.
        """
        rings = [[disks(p) for p in pieces] for pieces in candidates]
        judged = Judged([True] * len(candidates), len(self.placed), candidates, rings)
        judged.outlines = [[None] * len(p) for p in candidates]
        judged.rows = [[[] for _ in p] for p in candidates]
        judged.shapes = [[None] * len(p) for p in candidates]
        flat = [(c, k) for c, pieces in enumerate(candidates) for k in range(len(pieces))]
        ring = np.array([(r.x, r.y, r.outer, r.inner) for rs in rings for r in rs]).reshape(-1, 4)
        if not may_touch_arena:
            refused = self._surely_refused(ring)
            # the placed boxes are asked only about the pieces the disks left open
            left = np.flatnonzero(~refused).tolist()
            refused[left] = self._box_refused([candidates[flat[i][0]][flat[i][1]] for i in left])
            for (c, _), no in zip(flat, refused.tolist(), strict=True):
                if no:
                    judged.fits[c] = False
        for c, k in flat:
            if not judged.fits[c]:
                continue
            piece = candidates[c][k]
            outline = None if piece.kind == "cylinder" else world_outline(piece)
            judged.outlines[c][k] = outline
            judged.rows[c][k] = _bounds(piece, outline)
            if not self._in_arena(judged.rows[c][k], may_touch_arena):
                judged.fits[c] = False
        alive = [i for i, (c, _) in enumerate(flat) if judged.fits[c]]
        if not alive:
            return judged
        open_points = [(*flat[i], j) for i in alive for j in self._open_points(ring[i].tolist())]
        rows = np.array([judged.rows[flat[i][0]][flat[i][1]] for i in alive])
        pairs = self._open_placed(ring[alive], rows)
        open_placed = [(*flat[alive[a]], j) for a, j in pairs]
        if open_points or open_placed:
            self._measure(judged, open_points, open_placed)
        return judged

    def recheck(self, judged: Judged, c: int) -> bool:
        """Whether candidate ``c`` of a judgement (one that fits) fits the pieces placed since.

        Only the gap rule can change; it is decided for each new piece as :meth:`judge` decides
        it, on the outlines and bounds the judgement made.
        """
        gap = self.config.corridor_width
        for k, ring in enumerate(judged.rings[c]):
            bx0, by0, bx1, by1 = judged.rows[c][k]
            for j in range(judged.placed, len(self.placed)):
                x0, y0, mx1, my1 = self.keys[j].tolist()
                if max(x0 - bx1, y0 - by1, mx1 + bx0, my1 + by0) >= gap + NEAR:
                    continue
                px, py, outer, inner = self._disks[j].tolist()
                centres = math.hypot(px - ring.x, py - ring.y)
                if centres - outer - ring.outer >= gap + SLACK:
                    continue
                if centres - inner - ring.inner <= -SLACK:
                    continue
                if self._breaks_gap(judged, c, k, j):
                    return False
        return True

    def place(self, judged: Judged, c: int) -> None:
        """Place candidate ``c`` of a judgement (one that fits)."""
        pieces = judged.pieces[c]
        self.placed.extend(pieces)
        self._outlines.extend(judged.outlines[c])
        self._shapes.extend(judged.shapes[c])
        keys = np.asarray(judged.rows[c], dtype=np.float64)
        keys[:, 2:] *= -1.0
        self.keys = np.concatenate([self.keys, keys])
        new = np.array([(r.x, r.y, r.outer, r.inner) for r in judged.rings[c]])
        self._disks = np.concatenate([self._disks, new.reshape(-1, 4)])
        boxes = [p for p in pieces if p.kind == "box"]
        if boxes:
            start = len(self.placed) - len(pieces)
            self._boxes += [start + k for k, p in enumerate(pieces) if p.kind == "box"]
            frames = [(p.x, p.y, math.cos(p.yaw), math.sin(p.yaw), *p.size) for p in boxes]
            self._box_frames = np.concatenate([self._box_frames, np.array(frames)])

    def measure_all(self, pieces: list[Obstacle], may_touch_arena: bool = False) -> bool:
        """The verdict of :meth:`fits` from shapely alone, every point and placed piece measured.

        Places nothing: the reference the brackets' verdicts are tested against.
        """
        cfg = self.config
        outlines = [None if p.kind == "cylinder" else world_outline(p) for p in pieces]
        for piece, outline in zip(pieces, outlines, strict=True):
            if not self._in_arena(_bounds(piece, outline), may_touch_arena):
                return False
        placed = [self._shape(i) for i in range(len(self.placed))]
        for piece, outline in zip(pieces, outlines, strict=True):
            shape = shapely_footprint(piece, outline)
            if self._points and shapely.distance(shape, self._points).min() < cfg.clearance:
                return False
            if placed:
                d = shapely.distance(shape, placed)
                if np.any((d > TOUCH) & (d < cfg.corridor_width)):
                    return False
        return True

    def _surely_refused(self, ring: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Per piece (rows of ``x, y, outer, inner``), whether its disks show it breaks a rule.

        A refusal stays true as more pieces are placed. Not for pieces that may touch the arena.
        """
        cfg = self.config
        gap = cfg.corridor_width
        x, y, outer, inner = (ring[:, k : k + 1] for k in range(4))
        xmin, ymin, xmax, ymax = self.arena
        # the piece's box reaches at least ``inner`` past its centre on every side
        edges = np.minimum(np.minimum(x - xmin, y - ymin), np.minimum(xmax - x, ymax - y))
        refused: NDArray[np.bool_] = (edges - inner + SLACK < gap)[:, 0]
        if self.point_xy:
            px, py = np.asarray(self.point_xy).T
            close = _norm(x - px, y - py) - inner + SLACK < cfg.clearance
            refused |= close.any(axis=1)
        if self.placed:
            d, keys = self._disks, self.keys
            centres = _norm(x - d[:, 0], y - d[:, 1])
            # each piece's box lies in its outer disk's: (x0 - cx1, y0 - cy1, cx0 - x1, cy0 - y1)
            apart = np.maximum(
                np.maximum(keys[:, 0] - (x + outer), keys[:, 1] - (y + outer)),
                np.maximum(keys[:, 2] + (x - outer), keys[:, 3] + (y - outer)),
            )
            low = np.maximum(centres - d[:, 2] - outer, apart)
            high = centres - d[:, 3] - inner
            refused |= ((low > TOUCH + SLACK) & (high < gap - SLACK)).any(axis=1)
        return refused

    def _box_refused(self, pieces: list[Obstacle]) -> NDArray[np.bool_]:
        """Per piece, whether a placed box is surely too near it.

        The distance from a piece to a box is at most that of any of the piece's vertices (for a
        cylinder: its centre's, less its inner radius), and at least the gap between their
        projections on either of the box's axes (separating axes): both in closed form, for
        all pieces and boxes at once.
        """
        refused = np.zeros(len(pieces), dtype=bool)
        if not self._boxes or not pieces:
            return refused
        bx, by, cos, sin, hx, hy = self._box_frames.T
        px, py, off_in, off_out, starts = _probes(pieces)
        dx, dy = px[:, None] - bx, py[:, None] - by
        du = dx * cos + dy * sin
        dv = dy * cos - dx * sin
        reach = _norm(np.maximum(np.abs(du) - hx, 0.0), np.maximum(np.abs(dv) - hy, 0.0))
        high = np.minimum.reduceat(reach - off_in[:, None], starts, axis=0)
        gaps = []
        for along, half in ((du, hx), (dv, hy)):
            lo = np.minimum.reduceat(along - off_out[:, None], starts, axis=0)
            hi = np.maximum.reduceat(along + off_out[:, None], starts, axis=0)
            gaps.append(np.maximum(lo - half, -half - hi))
        low = np.maximum(gaps[0], gaps[1])
        gap = self.config.corridor_width
        near = (low > TOUCH + SLACK) & (high < gap - SLACK)
        found: NDArray[np.bool_] = np.any(near, axis=1)
        return found

    def _in_arena(self, row: list[float], may_touch_arena: bool) -> bool:
        """The arena rule, on a piece's exact bounding box."""
        gap = self.config.corridor_width
        xmin, ymin, xmax, ymax = self.arena
        bx0, by0, bx1, by1 = row
        if bx0 < xmin - 1e-9 or by0 < ymin - 1e-9 or bx1 > xmax + 1e-9 or by1 > ymax + 1e-9:
            return False
        for edge in (bx0 - xmin, by0 - ymin, xmax - bx1, ymax - by1):
            if edge < gap and not (may_touch_arena and edge <= 4e-3):
                return False
        return True

    def _open_points(self, ring: list[float]) -> list[int]:
        """The protected points a piece's outer disk does not keep clear of."""
        x, y, outer, _ = ring
        reach = self.config.clearance + outer + SLACK
        return [j for j, (px, py) in enumerate(self.point_xy) if math.hypot(x - px, y - py) < reach]

    def _open_placed(
        self, ring: NDArray[np.float64], rows: NDArray[np.float64]
    ) -> list[tuple[int, int]]:
        """The pairs (piece, placed piece) whose gap the bounding boxes and disks leave open.

        Args:
            ring: Per piece, ``x, y, outer, inner``.
            rows: Per piece, its exact bounding box.
        """
        if not self.placed:
            return []
        gap = self.config.corridor_width
        # (x0 - cx1, y0 - cy1, cx0 - x1, cy0 - y1) against every placed box
        probe = np.concatenate([rows[:, 2:], -rows[:, :2]], axis=1)
        apart = (self.keys[None, :, :] - probe[:, None, :]).max(axis=2)
        d = self._disks
        x, y, outer, inner = (ring[:, k : k + 1] for k in range(4))
        centres = _norm(d[:, 0] - x, d[:, 1] - y)
        far = centres - d[:, 2] - outer >= gap + SLACK
        overlap = centres - d[:, 3] - inner <= -SLACK  # the inner disks overlap: distance 0
        open_ = (apart < gap + NEAR) & ~far & ~overlap
        rows_i, cols = np.nonzero(open_)
        return list(zip(rows_i.tolist(), cols.tolist(), strict=True))

    def _measure(
        self,
        judged: Judged,
        open_points: list[tuple[int, int, int]],
        open_placed: list[tuple[int, int, int]],
    ) -> None:
        """Decide the open rules, measuring with shapely; refuse the candidates that break them."""
        for c, k, j in open_points:
            if judged.fits[c] and self._too_near_point(judged, c, k, j):
                judged.fits[c] = False
        for c, k, j in open_placed:
            if judged.fits[c] and self._breaks_gap(judged, c, k, j):
                judged.fits[c] = False

    def _too_near_point(self, judged: Judged, c: int, k: int, j: int) -> bool:
        """Whether piece ``k`` of candidate ``c`` lies closer than the clearance to point ``j``.

        A cylinder's 64-gon lies between its circle and the inscribed one: its centre's distance
        decides most cases without making the 64-gon.
        """
        clearance = self.config.clearance
        piece = judged.pieces[c][k]
        if piece.kind == "cylinder":
            px, py = self.point_xy[j]
            centre = math.hypot(piece.x - px, piece.y - py)
            (r,) = piece.size
            if centre - r * _INSCRIBED < clearance - SLACK:
                return True
            if centre - r >= clearance + SLACK:
                return False
        shape = _candidate_shape(judged, c, k)
        return float(shapely.distance(shape, self._points[j])) < clearance

    def _breaks_gap(self, judged: Judged, c: int, k: int, j: int) -> bool:
        """Whether candidate piece ``(c, k)`` and placed piece ``j`` break the gap rule.

        That is, lie closer than the gap without touching. Where a cylinder takes part, the
        distance to its centre (in closed form between two cylinders) brackets the distance to
        its 64-gon, which is made only when that is not enough.
        """
        gap = self.config.corridor_width
        a, b = judged.pieces[c][k], self.placed[j]
        if a.kind == "cylinder" or b.kind == "cylinder":
            ra = a.size[0] if a.kind == "cylinder" else 0.0
            rb = b.size[0] if b.kind == "cylinder" else 0.0
            if a.kind == "cylinder" and b.kind == "cylinder":
                centre = math.hypot(a.x - b.x, a.y - b.y)
            elif a.kind == "cylinder":
                centre = float(shapely.distance(shapely.points(a.x, a.y), self._shape(j)))
            else:
                centre = float(shapely.distance(_candidate_shape(judged, c, k), self._centre(j)))
            low = centre - ra - rb
            high = centre - (ra + rb) * _INSCRIBED  # below zero: the pieces overlap
            if low > TOUCH + SLACK and high < gap - SLACK:
                return True
            if low >= gap + SLACK or high <= -SLACK:
                return False
        d = float(shapely.distance(_candidate_shape(judged, c, k), self._shape(j)))
        return TOUCH < d < gap

    def _shape(self, i: int) -> shapely.Geometry:
        """The shapely footprint of placed piece ``i``, made once."""
        shape = self._shapes[i]
        if shape is None:
            shape = shapely_footprint(self.placed[i], self._outlines[i])
            self._shapes[i] = shape
        return shape

    def _centre(self, i: int) -> shapely.Geometry:
        """The centre of placed piece ``i`` as a shapely point."""
        return shapely.points(self.placed[i].x, self.placed[i].y)


def _candidate_shape(judged: Judged, c: int, k: int) -> shapely.Geometry:
    """The shapely footprint of piece ``k`` of candidate ``c``, made once."""
    shape = judged.shapes[c][k]
    if shape is None:
        shape = shapely_footprint(judged.pieces[c][k], judged.outlines[c][k])
        judged.shapes[c][k] = shape
    return shape


def _norm(dx: NDArray[np.float64], dy: NDArray[np.float64]) -> NDArray[np.float64]:
    """``hypot(dx, dy)`` to within rounding, for the brackets (which keep :data:`SLACK`)."""
    out: NDArray[np.float64] = np.sqrt(dx * dx + dy * dy)
    return out


def _probes(
    pieces: list[Obstacle],
) -> tuple[
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.float64],
    NDArray[np.intp],
]:
    """The points that stand for pieces in :meth:`Placer._box_refused`.

    A box's or polygon's vertices (offsets 0), a cylinder's centre with its inner and outer
    radii as offsets; with the index of each piece's first point.
    """
    local: list[tuple[float, float]] = []
    yaws: list[float] = []
    centres: list[tuple[float, float]] = []
    off_in: list[float] = []
    off_out: list[float] = []
    starts: list[int] = []
    for piece in pieces:
        starts.append(len(local))
        if piece.kind == "cylinder":
            pts = [(0.0, 0.0)]
            off_in.append(piece.size[0] * _INSCRIBED)
            off_out.append(piece.size[0])
        else:
            pts = list(local_outline(piece))
            off_in += [0.0] * len(pts)
            off_out += [0.0] * len(pts)
        local += pts
        yaws += [piece.yaw] * len(pts)
        centres += [(piece.x, piece.y)] * len(pts)
    lx, ly = np.array(local).T
    cx, cy = np.array(centres).T
    yaw = np.array(yaws)
    c, s = np.cos(yaw), np.sin(yaw)
    return (
        cx + c * lx - s * ly,
        cy + s * lx + c * ly,
        np.array(off_in),
        np.array(off_out),
        np.array(starts, dtype=np.intp),
    )


def _bounds(piece: Obstacle, outline: NDArray[np.float64] | None) -> list[float]:
    """A piece's bounding box ``[x0, y0, x1, y1]``, as shapely's of its footprint, to the bit.

    A cylinder's 64-gon has vertices at its circle's four extremes (multiples of 90 degrees,
    whose sines and cosines are exact); a polygon's box is its outline's extremes.
    """
    if outline is None:
        (r,) = piece.size
        return [piece.x - r, piece.y - r, piece.x + r, piece.y + r]
    xs, ys = outline.T.tolist()
    return [min(xs), min(ys), max(xs), max(ys)]
