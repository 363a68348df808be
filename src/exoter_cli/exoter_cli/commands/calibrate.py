"""`exoter calibrate`: fit the soil parameters to the paper's Table 4."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from exoter_cli.args import (
    PHYSICS_RATE_HZ,
    add_common,
    drive_model_deviation,
    finite,
    load_config,
    refuse_partial_write,
)
from exoter_core.config import load_project_config


def cmd_calibrate(args: argparse.Namespace) -> int:
    from exoter_core.evaluation.calibration import calibrate_terrain, write_fitted_params
    from exoter_core.world.sim import SimSettings

    config = load_config(args)
    ids = args.terrains or sorted(config.terrains)
    for tid in ids:
        config.terrain(tid)
    installed = config.config_dir / "terrains.yaml"
    if args.write:
        # A subset of --terrains is not partial: write_fitted_params rewrites only the given
        # terrains' `fitted:` lines and leaves the others as they are.
        partial = []
        if args.physics_rate != PHYSICS_RATE_HZ:  # the nodes run the physics at 500 Hz:
            # parameters fitted at another rate are not the ones that reproduce Table 4 there
            partial.append(f"--physics-rate {args.physics_rate:g} (full: {PHYSICS_RATE_HZ:g})")
        partial += drive_model_deviation(args, config)  # the nodes run the config's model
        refuse_partial_write(str(installed), partial)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    settings = SimSettings(physics_rate_hz=args.physics_rate)
    results = []
    for tid in ids:
        res = calibrate_terrain(config, tid, settings, log=lambda m: print(m, flush=True))
        results.append(res)
    report = {
        "terrains": [r.as_json() for r in results],
        "protocol": {
            "speed_mps": config.locomotion.planned_body_speed,
            "duration_s": config.locomotion.calibration.run_duration,
            "measure_after_s": config.locomotion.calibration.measure_after,
            "physics_rate_hz": args.physics_rate,
        },
    }
    (out / "calibration.json").write_text(json.dumps(report, indent=2) + "\n")
    fitted = {r.terrain_id: (r.bekker_modulus, r.shear_strength_coeff) for r in results}
    # the config's terrains.yaml with the fitted lines replaced, by the same writer: to
    # inspect (diff it with the config's) or to install by hand
    shutil.copyfile(installed, out / "terrains.yaml")
    write_fitted_params(out / "terrains.yaml", fitted)
    if args.write:
        write_fitted_params(installed, fitted)
        load_project_config(config.config_dir)  # the written file must load
    print(f"{'terrain':>7} {'sigma':>8} {'paper':>8} {'rho':>8} {'paper':>8}  accepted")
    for r in results:
        print(
            f"{r.terrain_id:>7} {r.measured.sigma:8.4f} {r.sigma_paper:8.4f} "
            f"{r.measured.rho:8.4f} {r.rho_paper:8.4f}  {'yes' if r.accepted else 'NO'}"
        )
    print(f"wrote {out / 'calibration.json'}")
    print(f"wrote {out / 'terrains.yaml'} (the config's, with the fitted parameters of "
          f"terrain(s) {' '.join(str(t) for t in ids)})")
    if args.write:
        print(f"wrote the fitted soil parameters of terrain(s) {' '.join(str(t) for t in ids)} "
              f"into {installed}")
    else:
        print(f"{installed.parent} left as it is; to install the fitted parameters there, "
              f"re-run with --write (or copy {out / 'terrains.yaml'} by hand)")
    return 0 if all(r.accepted for r in results) else 1


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("calibrate", help="fit the soil parameters to the paper's Table 4")
    add_common(p)
    p.add_argument("--out", required=True, help="folder for calibration.json")
    p.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    p.add_argument(
        "--write",
        action="store_true",
        help="also write the fitted parameters into config/terrains.yaml (a subset of "
        "--terrains is allowed: only their `fitted:` lines change; not with a --physics-rate "
        "other than 500); without it only --out is written",
    )
    p.set_defaults(func=cmd_calibrate)
