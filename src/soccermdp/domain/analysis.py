"""Why goals are conceded and chances missed: rules over one recorded match.

A match arrives as a :class:`MatchRecord` (typed lines of a match log,
docs/log-format.md; the infra reader builds it).  Every rule is a pure function
of it, so each can be checked on a few hand-made lines:

- **contacts** (:func:`contacts`): who touched the ball when, in PLAYING only: the
  log's ``touch`` events (a robot's body starts touching the ball) and its ``kick``
  events (a strike; ``miss`` is none).  A log written before ``touch`` events existed
  gets its touches from the frames instead (:func:`frame_touches`: a robot's centre
  comes within ``touch_distance + TOUCH_SLACK`` of the ball's), coarser at 10 Hz.
- **shots** (:func:`shots`): a kick whose annotated chosen kick's ideal target lies in
  the goal the kicker attacks (MODEL.md's rule: the path from the strike reaches the
  goal line within the posts), or whose ball, in the first frame after the strike,
  rolls towards the goal mouth with the requested distance reaching it (within
  ``SHOT_REACH``).
- **shot outcomes** (:func:`shot_outcome`): what comes next: the goal; the opponents'
  goalie touches it (saved); an opponent field player (blocked); the ball goes out
  without a touch (wide); the shooting team touches it again (kept); the phase ends.
- **goals conceded** (:func:`goal_causes`): an own goal (the log's ``own_goal``: the
  last touch was the conceding team's, a deflection); a rebound (the scorers had a
  shot saved in the ``REBOUND_WINDOW`` s before); the ball lost in the own half (the
  conceding team's last contact before the goal was in its own half and the scorers
  touched the ball after it); a shot (the scorers' last contact was a shot).
- **robots standing still** (:func:`still_spells`): a field player (not goalie, not
  penalised) that stays within ``STILL_DISTANCE`` of where it stood for ``STILL_TIME``
  s of PLAYING.
- **kicker count** (:func:`kicker_counts`): at every decision instant in PLAYING, how
  many robots of a team say role ``K``.
- **role stability** (:func:`role_stability`, issue 14): between consecutive decisions of a
  field player in PLAYING, changes of its role (K <-> P), slot switches (its positioning
  target jumps more than ``SLOT_JUMP``) and changes of its positioning mode.
- **team shape** (:func:`team_shape`, issue 14): per PLAYING frame, the field players' mean
  distance to their nearest teammate field player (spacing), the share of the field within
  ``COVER_RADIUS`` of one of them (coverage), and where they stood (a histogram in the
  team's attacking frame, +x towards the goal it attacks).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from soccermdp.domain.config import FieldSpec
from soccermdp.domain.sim.state import attacks_positive_x
from soccermdp.domain.sim.types import GOALIE_NUMBER, GamePhase, RobotKey, Side

#: A rebound: a goal this many s after the scorers' shot was saved.
REBOUND_WINDOW = 5.0
#: Standing still: within this distance (m) of where the robot stood ...
STILL_DISTANCE = 0.1
#: ... for at least this long (s) of PLAYING.
STILL_TIME = 10.0
#: A kick rolling towards the goal mouth is a shot when its requested distance times
#: this reaches the goal line (the realistic kick overshoots by ~10 % sd).
SHOT_REACH = 1.25
#: The ball's direction after a strike is read from the first frame within this (s).
AFTER_STRIKE = 0.5
#: Touches from frames (old logs): a robot this much (m) beyond body contact still touches.
TOUCH_SLACK = 0.03
#: A positioning robot switches slot when its target moves more than this (m) from one
#: decision to the next (eq. 19's targets move inside the reach disk; a coordinated robot's
#: jump when it changes slot; the coordination's hold radius).
SLOT_JUMP = 0.75
#: Two decisions of one robot further apart than this (s) are not consecutive.
DECISION_GAP = 0.5
#: Coverage: a point of the field is covered when a field player stands within this (m) ...
COVER_RADIUS = 1.5
#: ... measured on a lattice of this spacing (m) over the field.
COVER_STEP = 0.25
#: The cells (m) of the field players' position histogram.
SHAPE_CELL = 0.5


# ------------------------------------------------------------------ the record


@dataclass(frozen=True)
class Frame:
    """A ``frame`` line: the ball (x, y, vx, vy) and every robot's (x, y) in header order."""

    t: float
    phase: GamePhase
    half: int
    ball: tuple[float, float, float, float]
    robots: tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class LogEvent:
    """An ``event`` line (``side``/``number``/``x``/``y`` None where the kind has none)."""

    t: float
    kind: str
    side: Side | None = None
    number: int | None = None
    x: float | None = None
    y: float | None = None
    detail: str = ""


@dataclass(frozen=True)
class RobotDecision:
    """One robot's entry of a ``decisions`` line: its role and its chosen kick's target, if given."""

    key: RobotKey
    role: str
    kick: tuple[float, float] | None = None
    #: The positioning target and mode (world frame), if the brain gave them.
    target: tuple[float, float] | None = None
    mode: str | None = None


@dataclass(frozen=True)
class DecisionInstant:
    t: float
    robots: tuple[RobotDecision, ...]


@dataclass(frozen=True)
class MatchRecord:
    """A match log as typed lines, in file order (world frame, docs/log-format.md)."""

    home: str
    away: str
    field: FieldSpec
    robots: tuple[RobotKey, ...]
    frames: tuple[Frame, ...]
    events: tuple[LogEvent, ...]
    decisions: tuple[DecisionInstant, ...] = ()
    seed: int | None = None
    #: Robot radius + ball radius (m): centres this close touch (for logs without touch events).
    touch_distance: float = 0.1525

    def team(self, side: Side) -> str:
        return self.home if side is Side.HOME else self.away


# ------------------------------------------------------------------ the rules


@dataclass(frozen=True)
class Contact:
    """A robot's contact with the ball in PLAYING: a touch, or a strike (``kick`` its requested distance)."""

    t: float
    key: RobotKey
    x: float
    y: float
    half: int
    kick: float | None = None


def _playing_events(record: MatchRecord) -> Iterable[tuple[LogEvent, int]]:
    """The events that happen in PLAYING, with the half they happen in (from the ``phase`` events)."""
    phase = GamePhase.INITIAL
    half = 1
    for e in record.events:
        if e.kind == "phase":
            phase = GamePhase(e.detail) if e.detail in _PHASES else phase
            continue
        if e.kind == "half_time":
            half = 2
        if phase is GamePhase.PLAYING:
            yield e, half


_PHASES = frozenset(p.value for p in GamePhase)


def has_touch_events(record: MatchRecord) -> bool:
    """Whether the log records touches (``touch`` events, added within log format version 1)."""
    return any(e.kind == "touch" for e in record.events)


def frame_touches(record: MatchRecord) -> tuple[Contact, ...]:
    """Touches seen in the frames: a robot whose centre comes within touch distance of the ball's.

    One contact when it comes that close (not while it stays), PLAYING frames only; the
    substitute for ``touch`` events in logs written before them.
    """
    near = record.touch_distance + TOUCH_SLACK
    out: list[Contact] = []
    was = [False] * len(record.robots)
    for fr in record.frames:
        if fr.phase is not GamePhase.PLAYING:
            was = [False] * len(record.robots)
            continue
        bx, by = fr.ball[0], fr.ball[1]
        for k, key in enumerate(record.robots):
            if k >= len(fr.robots):
                continue
            now = math.hypot(fr.robots[k][0] - bx, fr.robots[k][1] - by) <= near
            if now and not was[k]:
                out.append(Contact(fr.t, key, bx, by, fr.half))
            was[k] = now
    return tuple(out)


def contacts(record: MatchRecord) -> tuple[Contact, ...]:
    """Every touch and strike (not ``miss``) in PLAYING, in time order (see the module docstring)."""
    out: list[Contact] = []
    from_frames = not has_touch_events(record)
    for e, half in _playing_events(record):
        if e.side is None or e.number is None or e.x is None or e.y is None:
            continue
        if e.kind == "touch":
            out.append(Contact(e.t, RobotKey(e.side, e.number), e.x, e.y, half))
        elif e.kind == "kick" and e.detail != "miss":
            try:
                dist = float(e.detail)
            except ValueError:
                continue
            out.append(Contact(e.t, RobotKey(e.side, e.number), e.x, e.y, half, dist))
    if from_frames:
        out.extend(frame_touches(record))
        out.sort(key=lambda c: c.t)  # stable: a strike before a touch seen in the same frame
    return tuple(out)


def goal_line_x(f: FieldSpec, side: Side, half: int) -> float:
    """x of the goal line ``side`` attacks in ``half``."""
    return f.half_length if attacks_positive_x(side, half) else -f.half_length


def crosses_goal_mouth(f: FieldSpec, x: float, y: float, tx: float, ty: float, goal_x: float) -> bool:
    """Whether the segment (x, y) -> (tx, ty) reaches the line x = goal_x with |y| <= G/2 there."""
    if (tx - goal_x) * (1.0 if goal_x > 0 else -1.0) < 0.0:
        return False  # the target is not beyond the line
    if tx == x:
        return abs(y) <= f.goal_width / 2
    yc = y + (goal_x - x) / (tx - x) * (ty - y)
    return abs(yc) <= f.goal_width / 2


def is_goalie(record: MatchRecord, key: RobotKey, t: float) -> bool:
    """The robot's role at ``t`` as its brain said (``G``), else the goalie number."""
    role = role_at(record, key, t)
    return role == "G" if role is not None else key.number == GOALIE_NUMBER


def role_at(record: MatchRecord, key: RobotKey, t: float) -> str | None:
    """The role of ``key`` at its last decision at or before ``t`` (None: it never said)."""
    d = _decision_at(record, key, t)
    return None if d is None else d.role


def _decision_at(record: MatchRecord, key: RobotKey, t: float) -> RobotDecision | None:
    lo, hi = 0, len(record.decisions)
    while lo < hi:  # the last instant with t' <= t
        mid = (lo + hi) // 2
        if record.decisions[mid].t <= t + 1e-9:
            lo = mid + 1
        else:
            hi = mid
    for k in range(lo - 1, max(-1, lo - 50), -1):  # the robot's newest entry (brains may skip instants)
        for r in record.decisions[k].robots:
            if r.key == key:
                return r
    return None


def _frame_after(record: MatchRecord, t: float) -> Frame | None:
    lo, hi = 0, len(record.frames)
    while lo < hi:
        mid = (lo + hi) // 2
        if record.frames[mid].t <= t + 1e-9:
            lo = mid + 1
        else:
            hi = mid
    if lo < len(record.frames) and record.frames[lo].t <= t + AFTER_STRIKE:
        return record.frames[lo]
    return None


@dataclass(frozen=True)
class Shot:
    """A strike at the goal: ``by_annotation`` its chosen kick's target, ``by_direction`` the ball's roll."""

    contact: Contact
    by_annotation: bool
    by_direction: bool


def shot_of(record: MatchRecord, c: Contact) -> Shot | None:
    """The strike ``c`` as a shot, or None when it is not one (see the module docstring)."""
    if c.kick is None:
        return None
    f = record.field
    gx = goal_line_x(f, c.key.side, c.half)
    d = _decision_at(record, c.key, c.t)
    by_annotation = d is not None and d.kick is not None and crosses_goal_mouth(f, c.x, c.y, *d.kick, gx)
    by_direction = False
    fr = _frame_after(record, c.t)
    if fr is not None:
        bx, by, vx, vy = fr.ball
        speed = math.hypot(vx, vy)
        if speed > 0.0 and vx * gx > 0.0:
            s = (gx - bx) / vx  # time to the goal line along the roll
            reach = math.hypot(gx - c.x, by + s * vy - c.y)
            by_direction = abs(by + s * vy) <= f.goal_width / 2 and reach <= SHOT_REACH * c.kick
    if not (by_annotation or by_direction):
        return None
    return Shot(c, by_annotation, by_direction)


def shots(record: MatchRecord) -> tuple[Shot, ...]:
    out = []
    for c in contacts(record):
        s = shot_of(record, c)
        if s is not None:
            out.append(s)
    return tuple(out)


#: What became of a shot.
OUTCOMES = ("goal", "saved", "blocked", "wide", "kept", "unresolved")


#: Events that end a shot without a contact.
_ENDS = frozenset({"goal", "ball_out", "phase", "half_time", "finished"})
#: A touch by the shooter itself this soon (s) after the strike is the ball leaving its foot.
LEAVING_FOOT = 0.3


def shot_outcome(
    record: MatchRecord, shot: Shot, all_contacts: Sequence[Contact] | None = None
) -> tuple[str, float]:
    """(outcome, when) of ``shot``: the first goal, contact, ball out or phase change after it.

    ``all_contacts``: :func:`contacts` of the record, if already at hand.
    """
    c = shot.contact
    cs = contacts(record) if all_contacts is None else all_contacts
    nxt = next(
        (
            o for o in cs
            if o.t >= c.t and o is not c and o != c
            and not (o.key == c.key and o.t - c.t < LEAVING_FOOT)
        ),
        None,
    )
    end = next((e for e in record.events if e.t >= c.t and e.kind in _ENDS), None)
    if end is not None and (nxt is None or end.t <= nxt.t):
        if end.kind == "goal":
            return ("goal" if end.side is c.key.side else "unresolved"), end.t
        if end.kind == "ball_out":
            return "wide", end.t
        return "unresolved", end.t
    if nxt is None:
        return "unresolved", record.frames[-1].t if record.frames else c.t
    if nxt.key.side is c.key.side:
        return "kept", nxt.t
    return ("saved" if is_goalie(record, nxt.key, nxt.t) else "blocked"), nxt.t


@dataclass(frozen=True)
class GoalCause:
    """A goal and why the conceding team let it in (the flags may combine)."""

    t: float
    scorer: Side
    own_goal: bool
    rebound: bool
    lost_in_own_half: bool
    from_shot: bool
    #: The conceding team's last contact in this play: ``kick``/``touch``, ``goalie_`` before it
    #: when the goalie's; ``none`` if it never touched the ball since the kick-off.
    last_contact: str = "none"

    @property
    def conceding(self) -> Side:
        return self.scorer.other

    @property
    def primary(self) -> str:
        """One cause per goal, the most specific first."""
        if self.own_goal:
            return "own_goal"
        if self.rebound:
            return "rebound"
        if self.lost_in_own_half:
            return "lost_in_own_half"
        if self.from_shot:
            return "shot"
        return "other"


def goal_causes(record: MatchRecord) -> tuple[GoalCause, ...]:
    """Every goal with its causes (module docstring)."""
    cs = contacts(record)
    saves = [
        (t, s.contact.key.side)
        for s in shots(record)
        for outcome, t in [shot_outcome(record, s, cs)]
        if outcome == "saved"
    ]
    out = []
    start = -math.inf  # when the current play began (the last phase -> playing)
    for e in record.events:
        if e.kind == "phase" and e.detail == GamePhase.PLAYING.value:
            start = e.t
        if e.kind != "goal" or e.side is None:
            continue
        scorer, conceding = e.side, e.side.other
        play = [c for c in cs if start <= c.t <= e.t]
        rebound = any(e.t - REBOUND_WINDOW <= t <= e.t and side is scorer for t, side in saves)
        theirs = [k for k, c in enumerate(play) if c.key.side is conceding]
        lost = False
        last_contact = "none"
        if theirs:
            last = play[theirs[-1]]
            own_goal_x = -goal_line_x(record.field, conceding, last.half)
            in_own_half = last.x * own_goal_x > 0.0
            scorers_after = any(c.key.side is scorer for c in play[theirs[-1] + 1 :])
            lost = in_own_half and scorers_after
            who = "goalie_" if is_goalie(record, last.key, last.t) else ""
            last_contact = who + ("kick" if last.kick is not None else "touch")
        ours = [c for c in play if c.key.side is scorer]
        from_shot = bool(ours) and ours[-1].kick is not None and shot_of(record, ours[-1]) is not None
        out.append(GoalCause(e.t, scorer, e.detail == "own_goal", rebound, lost, from_shot, last_contact))
    return tuple(out)


@dataclass(frozen=True)
class StillSpell:
    """A field player within ``STILL_DISTANCE`` of one spot from ``t0`` to ``t1`` (>= ``STILL_TIME`` s)."""

    key: RobotKey
    t0: float
    t1: float


def still_spells(
    record: MatchRecord, min_time: float = STILL_TIME, max_move: float = STILL_DISTANCE
) -> tuple[StillSpell, ...]:
    """Spells of standing still in PLAYING, per field player (not goalie, not penalised).

    A spell starts where the robot stands and lasts while it stays within ``max_move`` of
    that spot in consecutive eligible frames; one lasting ``min_time`` counts once (the
    next may start after it ends).
    """
    out: list[StillSpell] = []
    for idx, key in enumerate(record.robots):
        runs: list[list[tuple[float, float, float]]] = [[]]  # eligible stretches of (t, x, y)
        for fr in record.frames:
            ok = fr.phase is GamePhase.PLAYING and idx < len(fr.robots)
            if ok:
                role = role_at(record, key, fr.t)
                ok = role != "X" and (role != "G" if role is not None else key.number != GOALIE_NUMBER)
            if ok:
                runs[-1].append((fr.t, *fr.robots[idx]))
            elif runs[-1]:
                runs.append([])
        for run in runs:
            out.extend(_spells_in(key, run, min_time, max_move))
    return tuple(sorted(out, key=lambda s: (s.t0, s.key.side.value, s.key.number)))


def _spells_in(
    key: RobotKey, run: Sequence[tuple[float, float, float]], min_time: float, max_move: float
) -> list[StillSpell]:
    out = []
    i = 0
    n = len(run)
    while i < n:
        t0, x0, y0 = run[i]
        j = i
        while j + 1 < n and math.hypot(run[j + 1][1] - x0, run[j + 1][2] - y0) < max_move:
            j += 1
        if run[j][0] - t0 >= min_time - 1e-9:
            out.append(StillSpell(key, t0, run[j][0]))
            i = j + 1
        else:
            i += 1
    return out


@dataclass(frozen=True)
class KickerCount:
    """Decision instants in PLAYING at which a team had 0, 1 and 2 or more robots in role ``K``."""

    none: int = 0
    one: int = 0
    several: int = 0

    @property
    def instants(self) -> int:
        return self.none + self.one + self.several


def kicker_counts(record: MatchRecord) -> dict[Side, KickerCount]:
    """Per team, how many robots said ``K`` at each decision instant in PLAYING (teams that say roles)."""
    counts = {s: [0, 0, 0] for s in Side}
    fi = 0
    frames = record.frames
    for d in record.decisions:
        while fi + 1 < len(frames) and frames[fi + 1].t <= d.t + 1e-9:
            fi += 1
        if not frames or frames[fi].t > d.t + 1e-9 or frames[fi].phase is not GamePhase.PLAYING:
            continue
        for side in Side:
            mine = [r for r in d.robots if r.key.side is side]
            if not mine:
                continue
            k = sum(1 for r in mine if r.role == "K")
            counts[side][min(k, 2)] += 1
    return {s: KickerCount(*c) for s, c in counts.items()}


@dataclass(frozen=True)
class RoleStability:
    """How often a team's field players changed role, slot and mode (PLAYING only).

    ``seconds``: field-player seconds between consecutive decisions (the denominators);
    ``pairs``: how many consecutive pairs; ``positioning_pairs``: pairs positioning in both.
    """

    seconds: float = 0.0
    pairs: int = 0
    role_changes: int = 0
    positioning_pairs: int = 0
    slot_switches: int = 0
    mode_changes: int = 0

    def __add__(self, o: RoleStability) -> RoleStability:
        return RoleStability(
            self.seconds + o.seconds, self.pairs + o.pairs, self.role_changes + o.role_changes,
            self.positioning_pairs + o.positioning_pairs, self.slot_switches + o.slot_switches,
            self.mode_changes + o.mode_changes,
        )

    def per_minute(self, n: int) -> float:
        """``n`` per field-player minute (NaN without time)."""
        return 60.0 * n / self.seconds if self.seconds > 0.0 else math.nan


def _playing_at(record: MatchRecord) -> list[bool]:
    """For every decision instant: whether the frame in force then is in PLAYING."""
    out = []
    fi = 0
    frames = record.frames
    for d in record.decisions:
        while fi + 1 < len(frames) and frames[fi + 1].t <= d.t + 1e-9:
            fi += 1
        out.append(bool(frames) and frames[fi].t <= d.t + 1e-9 and frames[fi].phase is GamePhase.PLAYING)
    return out


def role_stability(record: MatchRecord, jump: float = SLOT_JUMP) -> dict[Side, RoleStability]:
    """Per team, role changes, slot switches and mode changes of its field players (K or P)
    between consecutive decisions in PLAYING (at most ``DECISION_GAP`` s apart)."""
    acc = {s: [0.0, 0, 0, 0, 0, 0] for s in Side}
    last: dict[RobotKey, tuple[float, RobotDecision]] = {}
    for d, playing in zip(record.decisions, _playing_at(record), strict=True):
        if not playing:
            last.clear()
            continue
        for r in d.robots:
            if r.role not in ("K", "P"):
                last.pop(r.key, None)
                continue
            prev = last.get(r.key)
            last[r.key] = (d.t, r)
            if prev is None or d.t - prev[0] > DECISION_GAP:
                continue
            a, p = acc[r.key.side], prev[1]
            a[0] += d.t - prev[0]
            a[1] += 1
            a[2] += p.role != r.role
            if p.role == "P" and r.role == "P":
                a[3] += 1
                if p.target is not None and r.target is not None:
                    a[4] += math.dist(p.target, r.target) > jump
                a[5] += p.mode != r.mode
    return {s: RoleStability(float(v[0]), *(int(x) for x in v[1:])) for s, v in acc.items()}


@dataclass(frozen=True, eq=False)
class TeamShape:
    """Spacing and coverage of a team's field players, summed over PLAYING frames.

    ``occupancy[i, j]``: field-player frames in cell (i, j) of ``SHAPE_CELL`` m, in the
    team's attacking frame (+x towards the goal it attacks).
    """

    frames: int = 0
    spacing_sum: float = 0.0
    coverage_sum: float = 0.0
    occupancy: tuple[tuple[int, ...], ...] = ()

    @property
    def spacing(self) -> float:
        """Mean distance (m) of a field player to its nearest teammate field player."""
        return self.spacing_sum / self.frames if self.frames else math.nan

    @property
    def coverage(self) -> float:
        """Mean share of the field within ``COVER_RADIUS`` of a field player."""
        return self.coverage_sum / self.frames if self.frames else math.nan

    def __add__(self, o: TeamShape) -> TeamShape:
        if not self.occupancy:
            occ = o.occupancy
        elif not o.occupancy:
            occ = self.occupancy
        else:
            occ = tuple(tuple(a + b for a, b in zip(r, q, strict=True)) for r, q in zip(
                self.occupancy, o.occupancy, strict=True))
        return TeamShape(self.frames + o.frames, self.spacing_sum + o.spacing_sum,
                         self.coverage_sum + o.coverage_sum, occ)


def team_shape(
    record: MatchRecord, radius: float = COVER_RADIUS, step: float = COVER_STEP
) -> dict[Side, TeamShape]:
    """Per team: spacing, coverage and occupancy of its field players (not goalie, not
    penalised, as their brains say; else not number 1) over the PLAYING frames."""
    import numpy as np

    f = record.field
    hx, hy = f.half_length, f.half_width
    lx = np.arange(-hx + 0.5 * step, hx, step)
    ly = np.arange(-hy + 0.5 * step, hy, step)
    lattice = np.stack(np.meshgrid(lx, ly, indexing="ij"), axis=-1).reshape(-1, 2)
    nx, ny = max(1, round(f.length / SHAPE_CELL)), max(1, round(f.width / SHAPE_CELL))
    occ = {s: np.zeros((nx, ny), dtype=np.int64) for s in Side}
    sums = {s: [0, 0.0, 0.0] for s in Side}
    r2 = radius * radius
    for fr in record.frames:
        if fr.phase is not GamePhase.PLAYING:
            continue
        for side in Side:
            pts = []
            for idx, key in enumerate(record.robots):
                if key.side is not side or idx >= len(fr.robots):
                    continue
                role = role_at(record, key, fr.t)
                if role == "X" or (role == "G" if role is not None else key.number == GOALIE_NUMBER):
                    continue
                pts.append(fr.robots[idx])
            if len(pts) < 2:
                continue
            xy = np.array(pts, dtype=np.float64)
            if not attacks_positive_x(side, fr.half):
                xy = -xy
            d = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
            np.fill_diagonal(d, np.inf)
            c = (lattice[:, None, 0] - xy[None, :, 0]) ** 2 + (lattice[:, None, 1] - xy[None, :, 1]) ** 2
            acc = sums[side]
            acc[0] += 1
            acc[1] += float(d.min(axis=1).mean())
            acc[2] += float((c.min(axis=1) <= r2).mean())
            i = np.clip(((xy[:, 0] + hx) / f.length * nx).astype(np.int64), 0, nx - 1)
            j = np.clip(((xy[:, 1] + hy) / f.width * ny).astype(np.int64), 0, ny - 1)
            np.add.at(occ[side], (i, j), 1)
    return {
        s: TeamShape(int(sums[s][0]), float(sums[s][1]), float(sums[s][2]),
                     tuple(tuple(int(v) for v in row) for row in occ[s]))
        for s in Side
    }


# ------------------------------------------------------------------ one match, per team


@dataclass(frozen=True)
class TeamReport:
    """What one team did in one or more matches (counts; ``matches`` to divide by)."""

    team: str
    matches: int = 0
    goals_for: int = 0
    goals_against: int = 0
    shots: dict[str, int] = field(default_factory=dict)
    conceded: dict[str, int] = field(default_factory=dict)
    conceded_flags: dict[str, int] = field(default_factory=dict)
    still: int = 0
    kickers: KickerCount = KickerCount()
    stability: RoleStability = RoleStability()
    shape: TeamShape = TeamShape()

    def __add__(self, other: TeamReport) -> TeamReport:
        def add(a: dict[str, int], b: dict[str, int]) -> dict[str, int]:
            return {k: a.get(k, 0) + b.get(k, 0) for k in sorted(set(a) | set(b))}

        return TeamReport(
            self.team,
            self.matches + other.matches,
            self.goals_for + other.goals_for,
            self.goals_against + other.goals_against,
            add(self.shots, other.shots),
            add(self.conceded, other.conceded),
            add(self.conceded_flags, other.conceded_flags),
            self.still + other.still,
            KickerCount(
                self.kickers.none + other.kickers.none,
                self.kickers.one + other.kickers.one,
                self.kickers.several + other.kickers.several,
            ),
            self.stability + other.stability,
            self.shape + other.shape,
        )


#: The conceding team's last contact before a goal (:attr:`GoalCause.last_contact`).
LAST_CONTACTS = ("kick", "touch", "goalie_kick", "goalie_touch", "none")
#: The causes a conceded goal can have (flags; ``primary`` picks one).
CAUSES = ("own_goal", "rebound", "lost_in_own_half", "shot", "other")


def analyse(record: MatchRecord) -> dict[Side, TeamReport]:
    """Both teams' reports for one match."""
    cs = contacts(record)
    all_shots = [(s, shot_outcome(record, s, cs)[0]) for s in shots(record)]
    goals = goal_causes(record)
    still = still_spells(record)
    kickers = kicker_counts(record)
    stability = role_stability(record)
    shape = team_shape(record)
    out = {}
    for side in Side:
        mine = [o for s, o in all_shots if s.contact.key.side is side]
        against = [g for g in goals if g.conceding is side]
        flags = {
            "own_goal": sum(g.own_goal for g in against),
            "rebound": sum(g.rebound for g in against),
            "lost_in_own_half": sum(g.lost_in_own_half for g in against),
            "shot": sum(g.from_shot for g in against),
            **{f"last_{k}": sum(g.last_contact == k for g in against) for k in LAST_CONTACTS},
        }
        out[side] = TeamReport(
            record.team(side),
            1,
            sum(1 for g in goals if g.scorer is side),
            len(against),
            {o: mine.count(o) for o in OUTCOMES},
            {c: sum(1 for g in against if g.primary == c) for c in CAUSES},
            flags,
            sum(1 for s in still if s.key.side is side),
            kickers[side],
            stability[side],
            shape[side],
        )
    return out


def by_team(reports: Iterable[dict[Side, TeamReport]]) -> dict[str, TeamReport]:
    """Reports summed per team name over matches (a team playing itself counts twice)."""
    out: dict[str, TeamReport] = {}
    for match in reports:
        for r in match.values():
            out[r.team] = out[r.team] + r if r.team in out else r
    return dict(sorted(out.items()))
