"""Study (gap 4): which feet's load, and which part of its signal, does the unperturbed DS-walk rest on?

    python studies/load_transient.py [--csv F]   # 0.23 m/s, k2 = 0.07, seeds 0-5: 54 episodes, about 1.3 min
    python studies/load_transient.py --speed 1.55 --seeds 12   # the canter band, seeds 0-11

A 5 ms low-pass of every foot's load (``feedback.load_filter_tau``) turns the DS-walks at 0.23 m/s
into LS-walks (docs/reproduction.md, section 6, gap 4). Here the load is changed for some feet only,
by wrapping the controller's pure step (``gaitsim.controller.control_step``) for the study; the
shipped controller is not touched:

- ``all 5 ms``: the shipped low-pass on every foot, through the wrapper (a check: it must repeat
  ``feedback.load_filter_tau=0.005``, tests/test_load_transient.py);
- ``fore 5 ms`` / ``hind 5 ms``: the same first-order low-pass, on the fore feet (LF, RF) or the hind
  feet (LH, RH) only;
- ``clip 60 N`` / ``clip 30 N``: every foot's load capped (three / one and a half times the walk's
  stance load), which cuts the 1-2 ms landing spike's height and impulse but leaves its timing and the
  stance loads;
- ``fore delayed 5 ms`` / ``2 ms``: the fore feet's load as it was 5 / 2 ms earlier, not smoothed (a
  low-pass both smooths and delays); ``all delayed 5 ms``: every foot's.
"""
from __future__ import annotations

import argparse
from multiprocessing import get_context

import pandas as pd

from gaitsim.controller import ControllerState, control_step

VARIANTS = {"raw": None, "all 5 ms": (0, 1, 2, 3), "fore 5 ms": (0, 1), "hind 5 ms": (2, 3),
            "clip 60 N": ("clip", 60.0), "clip 30 N": ("clip", 30.0), "fore delayed 5 ms": ("delay", 0.005),
            "fore delayed 2 ms": ("delay", 0.002), "all delayed 5 ms": ("delay", 0.005, (0, 1, 2, 3))}
TAU = 0.005


def patched_step(variant):
    """A control_step that feeds the CPG a changed load (the state keeps the changed load, as the
    shipped filter does)."""
    if variant is None:
        return control_step

    past = []   # the fore feet's loads of the last steps, for the delay

    def step(state: ControllerState, sen, p, dt):
        if variant[0] == "clip":
            sen = sen._replace(load=tuple(min(x, variant[1]) for x in sen.load))
        elif variant[0] == "delay":   # these feet's load as it was variant[1] s ago, unsmoothed
            legs = variant[2] if len(variant) > 2 else (0, 1)
            past.append(sen.load)
            n = int(round(variant[1] / dt))
            old = past.pop(0) if len(past) > n else (0.0,) * 4
            sen = sen._replace(load=tuple(old[i] if i in legs else x for i, x in enumerate(sen.load)))
        else:
            al = dt / (TAU + dt)
            prev = state.load_filtered
            sen = sen._replace(load=tuple(prev[i] + al * (x - prev[i]) if i in variant else x
                                          for i, x in enumerate(sen.load)))
        return control_step(state, sen, p, dt)
    return step


def run(job: tuple[str, int, float]) -> dict:
    variant_name, seed, speed = job
    from quick import run_with_step  # studies/ is the script's folder, hence on sys.path
    row = run_with_step(patched_step(VARIANTS[variant_name]),
                        [f"speed={speed}", "feedback.k2=0.07", f"seed={seed}", "duration=20"])
    row.update(variant=variant_name)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv")
    ap.add_argument("--speed", type=float, default=0.23)
    ap.add_argument("--seeds", type=int, default=6)
    args = ap.parse_args()
    jobs = [(v, s, args.speed) for v in VARIANTS for s in range(args.seeds)]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(run, jobs, chunksize=2))
    if args.csv:
        df.to_csv(args.csv, index=False)
    g = df.groupby("variant", sort=False).agg(gaits=("gait", lambda x: " ".join(f"{k} {n}" for k, n in
                                                                            x.value_counts().items())),
                                              tilts=("tilt_pair1", lambda x: " ".join(sorted(set(x)))))
    print(g.to_string())


if __name__ == "__main__":
    main()
