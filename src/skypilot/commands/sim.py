"""``skypilot sim vehicle --url URL``: run the PX4-like simulated vehicle until Ctrl-C.

It speaks PX4's side of MAVLink (see ``skypilot.sim.vehicle``), so ``skypilot mavlink ...`` or
the ``mavlink_bridge`` node can be tried without a flight controller. The default URL sends
to 14540 like PX4 SITL's onboard link; ``udpin:127.0.0.1:14550`` makes it wait for clients.

Exit codes: 0 stopped (Ctrl-C or --duration), 1 the vehicle's thread died, 2 user error.
"""

from __future__ import annotations

import argparse
import logging
import sys
import time

from skypilot.errors import RefusedInputError
from skypilot.mavlink.frames import parse_latlon
from skypilot.sim.faults import FaultConfig
from skypilot.sim.vehicle import PX4_SITL_HOME, SimConfig, SimVehicle
from skypilot.validation import check_int, check_number


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("sim", help="simulated stand-ins (PX4-like vehicle)")
    sub = p.add_subparsers(dest="sim_command", metavar="ACTION")
    sub.required = True
    v = sub.add_parser("vehicle", help="run a PX4-like vehicle over UDP")
    v.add_argument("--url", default="udpout:127.0.0.1:14540",
                   help="udpout:HOST:PORT (send, like SITL) or udpin:HOST:PORT (listen); "
                        "default udpout:127.0.0.1:14540")
    v.add_argument("--home", default=f"{PX4_SITL_HOME.lat_deg},{PX4_SITL_HOME.lon_deg},"
                   f"{PX4_SITL_HOME.alt_m}", metavar="LAT,LON[,ALT]",
                   help="home position (default PX4 SITL's)")
    v.add_argument("--sysid", type=int, default=1, help="vehicle system id (default 1)")
    v.add_argument("--speed", type=float, default=5.0, help="max horizontal speed m/s (default 5)")
    v.add_argument("--time-scale", type=float, default=1.0, help="run physics N x real time")
    v.add_argument("--drop-in", type=float, default=0.0, help="drop probability to the vehicle")
    v.add_argument("--drop-out", type=float, default=0.0, help="drop probability from the vehicle")
    v.add_argument("--delay", type=float, default=0.0, help="added latency, seconds")
    v.add_argument("--signing-key", default="", metavar="FILE", help="MAVLink 2 signing key file")
    v.add_argument("--startup", type=float, default=30.0, metavar="S",
                   help="seconds after boot during which PX4 refuses to arm, as its estimator "
                        "starts (default 30, as PX4 SIH measured; 0 for none)")
    v.add_argument("--range-height", action="store_true",
                   help="the range finder as height reference (EKF2_HGT_REF 2, EKF2_RNG_CTRL 2): "
                        "a height estimate within +-0.1 m instead of PX4's default error")
    v.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="a PX4 parameter at start, e.g. NAV_DLL_ACT=2 (repeatable)")
    v.add_argument("--duration", type=float, default=0.0, help="stop after N seconds (0 = never)")
    v.add_argument("-v", "--verbose", action="store_true", help="log every event")
    v.set_defaults(func=_vehicle)


def _params(items: list[str]) -> dict[str, float]:
    """``NAME=VALUE`` flags as sim parameters (SimConfig refuses unknown names by name)."""
    out: dict[str, float] = {}
    for item in items:
        name, _, value = item.partition("=")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise RefusedInputError(f"--param {item!r}: expected NAME=NUMBER") from None
    return out


def _vehicle(args: argparse.Namespace) -> int:
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(asctime)s %(name)s: %(message)s")
    home = parse_latlon(args.home, "--home")
    if len(args.home.split(",")) == 2:
        home = type(home)(home.lat_deg, home.lon_deg, PX4_SITL_HOME.alt_m)
    # the flags by their own names (SimConfig and FaultConfig check them again as settings)
    check_int("--sysid", args.sysid, 1, 255)
    check_number("--speed", args.speed, 0.0, 100.0, lo_open=True)
    check_number("--time-scale", args.time_scale, 0.0, 100.0, lo_open=True)
    check_number("--drop-in", args.drop_in, 0.0, 1.0)
    check_number("--drop-out", args.drop_out, 0.0, 1.0)
    check_number("--delay", args.delay, 0.0, 10.0)
    check_number("--duration", args.duration, 0.0, 1e7)
    check_number("--startup", args.startup, 0.0, 3600.0)
    params = _params(args.param)
    if args.range_height:
        params.update({"EKF2_HGT_REF": 2.0, "EKF2_RNG_CTRL": 2.0})
    cfg = SimConfig(url=args.url, sysid=args.sysid, home=home, max_speed_m_s=args.speed,
                    time_scale=args.time_scale, signing_key_file=args.signing_key,
                    estimator_startup_s=args.startup, params=params)
    faults = FaultConfig(drop_in=args.drop_in, drop_out=args.drop_out, delay_s=args.delay)
    sim = SimVehicle(cfg, faults).start()
    try:  # from the line that says Ctrl-C stops it (a SIGINT can land while it is being printed)
        host, port = sim.local_address
        print(f"sim vehicle {args.sysid}/1 on {args.url} (bound {host}:{port}); Ctrl-C stops",
              flush=True)
        t0 = time.monotonic()
        next_report = t0
        while not args.duration or time.monotonic() - t0 < args.duration:
            if not sim.alive:  # never report a dead vehicle as running
                print("skypilot sim: error: the vehicle's thread stopped (see the log)",
                      file=sys.stderr)
                return 1
            if time.monotonic() >= next_report:
                s = sim.snapshot()
                n, e, d = s["pos_ned"]
                print(f"{s['mode']:<13} {'armed' if s['armed'] else 'disarmed':<8} "
                      f"NED {n:6.2f} {e:6.2f} {d:6.2f}  mission {s['mission_current']}/"
                      f"{len(s['mission'])}{'  failsafe: ' + s['failsafe'] if s['failsafe'] else ''}",
                      flush=True)
                next_report += 5.0
            time.sleep(0.1)
    except KeyboardInterrupt:  # Ctrl-C is how it is stopped (launch's SIGINT too): exit 0
        pass
    finally:
        sim.stop()
    return 0
