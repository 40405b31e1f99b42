"""How long the approach-and-kick skill takes to line a kick up, in the engine (session 11).

One field player of ours starts ``d`` m behind the ball, facing it, and is asked to kick it
towards a direction turned by ``turn`` from straight on; everybody else stands far away.  The
time to the kick, less the straight-on time from the same distance, is what a turn costs; a
least-squares line through the origin over every (d, turn) gives seconds per radian, the
number ``DecisionParams.align_time`` prices (``mdp-lineup``'s ``LINEUP_TIME``).

    .venv/bin/python docs/results/session11/scripts/lineup.py [--noise realistic] [--seeds 6] [--swift]

``--swift`` times ``SWIFT_APPROACH``, the quicker line-up of ``mdp-swift`` (session 12); without
it, the shared skill's defaults, as session 11 measured them.

Prints the medians (s) per start distance and turn, each turn's extra time per radian, and the
fitted line.  Seeds: 100 * i + (1 for a left turn, 0 for a right one), i < --seeds.
"""

from __future__ import annotations

import argparse
import math
import statistics

from soccermdp.domain.config import preset
from soccermdp.domain.frame import Point, Pose
from soccermdp.domain.sim.match import LocalBrains, MatchConfig, run_match
from soccermdp.domain.sim.noise import noise_profile
from soccermdp.domain.sim.scenario import Scenario, scenario_state
from soccermdp.domain.sim.spec import sim_spec
from soccermdp.domain.sim.types import STAND, Annotation, BodySpec, Perception, RobotCommand, Side
from soccermdp.domain.skills.kick import (
    DEFAULT_APPROACH,
    SWIFT_APPROACH,
    ApproachParams,
    approach_and_kick,
    kick_standoff,
)

TURNS = (0, 30, 60, 90, 120, 150, 180)
BALL = Point(0.0, 0.0)


class Kicker:
    """Approach the ball and kick it towards one fixed direction."""

    def __init__(self, body: BodySpec, direction: float, params: ApproachParams) -> None:
        self.body, self.direction, self.params = body, direction, params

    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        ball = p.ball if p.ball is not None else BALL
        return approach_and_kick(p, self.body, ball, self.direction, 1.0, self.params), Annotation("K")


class Stand:
    def think(self, p: Perception) -> tuple[RobotCommand, Annotation]:
        return STAND, Annotation("P")


class FirstKick:
    """A match sink that keeps the time of the first kick."""

    kick: float | None = None

    def start(self, header: object) -> None: ...
    def frame(self, state: object) -> None: ...
    def decisions(self, time: float, decisions: object) -> None: ...
    def flush(self) -> None: ...
    def finish(self, result: object) -> None: ...

    def events(self, events: list) -> None:  # type: ignore[type-arg]
        for e in events:
            if e.kind == "kick" and self.kick is None:
                self.kick = e.time


def kick_time(
    d: float, turn: float, noise: str, seed: int, params: ApproachParams = DEFAULT_APPROACH
) -> float:
    p = preset("spl2009")
    spec = sim_spec(p)
    scene = Scenario(
        ball=(BALL.x, BALL.y),
        home=((1, Pose(-2.7, 0.0, 0.0)), (2, Pose(-d, 0.0, 0.0)), (3, Pose(-2.0, 1.5, 0.0))),
        away=((1, Pose(2.7, 0.0, math.pi)), (2, Pose(2.0, 1.7, math.pi)), (3, Pose(2.0, -1.7, math.pi))),
    )
    config = MatchConfig(spec, noise_profile(noise), 60.0, seed, preset_name=p.name)
    start = scenario_state(spec, scene, 60.0)
    brains = {
        r.key: Kicker(spec.body, turn, params) if r.key.side is Side.HOME and r.key.number == 2 else Stand()
        for r in start.robots
    }
    sink = FirstKick()
    run_match(config, start, LocalBrains(brains), [sink])  # type: ignore[arg-type]
    return math.nan if sink.kick is None else sink.kick


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--noise", default="realistic")
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--swift", action="store_true", help="time SWIFT_APPROACH (mdp-swift's)")
    a = ap.parse_args()
    params = SWIFT_APPROACH if a.swift else DEFAULT_APPROACH
    standoff = kick_standoff(sim_spec(preset("spl2009")).body)
    num = den = 0.0
    skill = "SWIFT_APPROACH" if a.swift else "DEFAULT_APPROACH"
    print(f"{skill}; noise {a.noise}, {a.seeds} seeds a turn and side; median time to the kick (s)")
    print("start d (m) | " + " | ".join(f"{t} deg" for t in TURNS) + " | s/rad (fit)")
    for d in (standoff, 0.5, 1.0, 2.0):
        med = {}
        for t in TURNS:
            times = [
                kick_time(d, sign * math.radians(t), a.noise, 100 * i + (sign > 0), params)
                for i in range(a.seeds)
                for sign in ((1,) if t == 0 else (1, -1))
            ]
            med[t] = statistics.median(times)
        n = sum((med[t] - med[0]) * math.radians(t) for t in TURNS)
        dd = sum(math.radians(t) ** 2 for t in TURNS)
        num, den = num + n, den + dd
        print(f"{d:.3f} | " + " | ".join(f"{med[t]:.2f}" for t in TURNS) + f" | {n / dd:.2f}", flush=True)
    print(f"extra time per radian over every start: {num / den:.2f} s")


if __name__ == "__main__":
    main()
