"""Study (mechanism, gaps 4 and 6): the load sensed in the leg's extensor instead of under the foot.

    python studies/extensor_load.py [--csv F]            # 5 speeds x 5 variants x seeds 0-5: 150 episodes, ~3 min
    python studies/extensor_load.py --speeds 0.23 --seeds 12

The paper feeds back the foot's load (a tactile sensor under the foot), after Pearson's
load-sensitive receptors in the ankle extensor muscles (paper, introduction). gaitsim feeds the raw
contact normal force (docs/modelling-choices.md). A receptor in the extensor senses the muscle's
force instead: here the force the leg's linear actuator (the knee) exerts to extend the leg, as the
controller commanded it one step earlier, its positive part (an extensor pulls, it does not push
back). Standing it carries the body's weight less the lower leg and foot (about 14.7 N per leg
against 17.2 N under the foot); it has no 1-2 ms landing spike of the rigid contact, but a transient
of its own: when the CPG switches a leg to stance the stance PD pushes the retracted leg out, 100-240
N (above 50 N for 4-7 ms), with the foot still in the air, and in swing it is often a few N above zero. So two
forms are run: the force as it is (``extensor``), and the force only while the foot touches the
ground (``extensor in contact``), which drops the push in the air.

Variants, at k2 = 0.07 unless named:

- ``foot``: the shipped controller, unwrapped (the reference);
- ``extensor`` / ``extensor in contact``: the extensor force, same k2 (about 15% less feedback standing);
- ``extensor k2 x1.17`` / ``extensor in contact k2 x1.17``: the same with k2 = 0.0817, the same
  feedback standing.

The shipped controller is not touched: the study wraps its pure step
(``gaitsim.controller.control_step``), as studies/load_transient.py does.
"""
from __future__ import annotations

import argparse
from multiprocessing import get_context

import pandas as pd

from gaitsim.controller import ControllerState, control_step

STANDING = 17.17 / 14.72    # foot load / extensor force per leg, standing (7.0 kg vs 6.0 kg above the knee)
K2_SAME = round(0.07 * STANDING, 4)   # 0.0817 /N
# name -> (load signal: None = the foot's contact force, "all" = extensor force, "contact" = it while the foot is down; k2)
VARIANTS = {"foot": (None, 0.07), "extensor": ("all", 0.07), "extensor in contact": ("contact", 0.07),
            "extensor k2 x1.17": ("all", K2_SAME), "extensor in contact k2 x1.17": ("contact", K2_SAME)}
SPEEDS = (0.23, 1.08, 1.55, 2.0, 2.7)


def extensor_step(in_contact: bool = False):
    """A control_step whose load is the positive part of the last commanded knee force (with
    ``in_contact``, zero while the foot is off the ground)."""
    last = [(0.0,) * 4]

    def step(state: ControllerState, sen, p, dt):
        sen = sen._replace(load=tuple(max(0.0, f) if (c or not in_contact) else 0.0
                                      for f, c in zip(last[0], sen.contact)))
        state, cmd = control_step(state, sen, p, dt)
        last[0] = cmd.knee_force
        return state, cmd
    return step


def run(job: tuple[str, str | None, float, int, float]) -> dict:
    name, signal, k2, seed, speed = job
    from quick import run_with_step  # studies/ is the script's folder, hence on sys.path
    row = run_with_step(extensor_step(signal == "contact") if signal else None,
                        [f"speed={speed}", f"feedback.k2={k2}", f"seed={seed}", "duration=20"])
    row.update(variant=name, target=speed, k2=k2)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv")
    ap.add_argument("--speeds", type=float, nargs="+", default=SPEEDS)
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    ap.add_argument("--k2", type=float, nargs="+", default=[],
                    help="instead of --variants: the extensor force with each of these k2")
    args = ap.parse_args()
    if args.k2:
        VARIANTS.update({f"extensor k2={k}": ("all", k) for k in args.k2})
        args.variants = [f"extensor k2={k}" for k in args.k2]
    jobs = [(v, *VARIANTS[v], s, sp) for sp in args.speeds for v in args.variants for s in range(args.seeds)]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(run, jobs, chunksize=1))
    if args.csv:
        df.to_csv(args.csv, index=False)
    df = df.assign(g=df.gait.where(df.steady, "~" + df.gait.astype(str)).where(df.status == "ok", "FELL"))
    g = df.groupby(["target", "variant"], sort=False).apply(lambda x: pd.Series({
        "gaits by seed": " ".join(x.sort_values("seed").g),
        "speed": f"{x.speed.min():.2f}-{x.speed.max():.2f}",
        "lags": " ".join(f"{a:+.2f}/{b:+.2f}" for a, b in zip(x.lag1, x.lag2)),
        "tilts": " ".join(f"{a[0]}{b[0]}" for a, b in zip(x.tilt_pair1.astype(str), x.tilt_pair2.astype(str))),
        "pitch_mean_deg": f"{57.2958 * x.pitch_mean.mean():+.2f}"}), include_groups=False)
    with pd.option_context("display.width", 250, "display.max_colwidth", 90):
        print(g.to_string())


if __name__ == "__main__":
    main()
