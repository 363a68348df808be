"""`exoter calibrate`: fit the soil parameters to the paper's Table 4."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from exoter_cli.args import add_common, finite
from exoter_core.config import load_project_config


def cmd_calibrate(args: argparse.Namespace) -> int:
    from exoter_core.calibration import calibrate_terrain, write_fitted_params
    from exoter_core.sim import SimSettings

    config = load_project_config(args.config_dir)
    ids = args.terrains or sorted(config.terrains)
    for tid in ids:
        config.terrain(tid)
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
    if not args.no_write:
        path = config.config_dir / "terrains.yaml"
        write_fitted_params(
            path, {r.terrain_id: (r.bekker_modulus, r.shear_strength_coeff) for r in results}
        )
        load_project_config(config.config_dir)  # the written file must load
        print(f"wrote fitted soil parameters to {path}")
    print(f"{'terrain':>7} {'sigma':>8} {'paper':>8} {'rho':>8} {'paper':>8}  accepted")
    for r in results:
        print(
            f"{r.terrain_id:>7} {r.measured.sigma:8.4f} {r.sigma_paper:8.4f} "
            f"{r.measured.rho:8.4f} {r.rho_paper:8.4f}  {'yes' if r.accepted else 'NO'}"
        )
    print(f"wrote {out / 'calibration.json'}")
    return 0 if all(r.accepted for r in results) else 1


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("calibrate", help="fit the soil parameters to the paper's Table 4")
    add_common(p)
    p.add_argument("--out", required=True, help="folder for calibration.json")
    p.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    p.add_argument(
        "--no-write",
        action="store_true",
        help="do not write the fitted parameters into config/terrains.yaml",
    )
    p.set_defaults(func=cmd_calibrate)
