"""``skypilot mavlink ...``: talk to a PX4 (or ``skypilot sim vehicle``) from a shell.

* ``skypilot mavlink upload --url URL --origin LAT,LON --plan FILE``: check the plan against
  the geofence, upload it as a mission (GLOBAL_RELATIVE_ALT_INT waypoints), read it back and
  compare. Nothing is sent when any cell is outside the field.
* ``skypilot mavlink status --url URL``: wait for the autopilot and print what it reports.

Exit codes: 0 done, 1 the vehicle or the link said no (the message says why), 2 user error.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
from pathlib import Path

from skypilot.mavlink.bridge import BridgeConfig, VehicleBridge
from skypilot.mavlink.frames import parse_latlon
from skypilot.mavlink.link import LinkConfig
from skypilot.mavlink.mission import MissionTimeouts
from skypilot.mavlink.safety import MAX_SPEED_LIMIT_M_S, SafetyLimits, check_cells
from skypilot.validation import check_int, check_number, check_resolution


def load_plan_cells(path: str | Path) -> list[tuple[int, int]]:
    """Cells from a JSON plan file: ``[[x, y], ...]``, ``{"cells": [[x, y], ...]}`` or
    ``{"cells": [{"x": .., "y": ..}, ...]}`` (a PathPlan as JSON)."""
    try:
        data = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{path}: not JSON ({exc})") from None
    except RecursionError:
        raise ValueError(f"{path}: JSON nested too deeply") from None
    except OSError as exc:
        raise ValueError(f"{path}: cannot read ({exc.strerror or exc})") from None
    cells = data.get("cells") if isinstance(data, dict) else data
    if not isinstance(cells, list):
        raise ValueError(f"{path}: expected a list of cells or an object with 'cells'")
    out: list[tuple[int, int]] = []
    for i, c in enumerate(cells):
        try:
            x, y = (c["x"], c["y"]) if isinstance(c, dict) else c
            # true/false are not coordinates; Infinity and NaN are not cells
            if any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in (x, y)):
                raise TypeError
            if int(x) != x or int(y) != y:
                raise TypeError
            out.append((int(x), int(y)))
        except (TypeError, ValueError, KeyError, OverflowError):
            raise ValueError(f"{path}: cell {i} is not an integer pair: {c!r}") from None
    return out


def _xy(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"expected X,Y metres, got {text!r}") from None
    return check_number("--grid-origin x", x, -1e6, 1e6), check_number("--grid-origin y", y, -1e6, 1e6)


def _add_link_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--url", default="udpin:0.0.0.0:14540",
                   help="udpin:HOST:PORT, udpout:HOST:PORT or serial:DEVICE:BAUD "
                        "(default udpin:0.0.0.0:14540, where PX4 SITL sends)")
    p.add_argument("--sysid", type=int, default=1, help="our system id (default 1)")
    p.add_argument("--compid", type=int, default=191, help="our component id (default 191)")
    p.add_argument("--signing-key", default="", metavar="FILE", help="MAVLink 2 signing key file")
    p.add_argument("--connect-timeout", type=float, default=10.0,
                   help="seconds to wait for the autopilot (default 10)")
    p.add_argument("-v", "--verbose", action="store_true", help="log every protocol step")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("mavlink", help="PX4 over MAVLink: upload a plan, show status")
    sub = p.add_subparsers(dest="mavlink_command", metavar="ACTION")
    sub.required = True

    up = sub.add_parser("upload", help="check a cell plan and upload it as a PX4 mission")
    _add_link_args(up)
    up.add_argument("--origin", required=True, metavar="LAT,LON",
                    help="geodetic position of the field's ENU origin (degrees)")
    up.add_argument("--plan", required=True, metavar="FILE", help="JSON plan (cells)")
    up.add_argument("--altitude", type=float, default=0.8, help="metres above home (default 0.8)")
    up.add_argument("--resolution", type=float, default=2.0, help="cell size in metres (default 2)")
    up.add_argument("--width", type=int, default=10, help="field width in cells (default 10)")
    up.add_argument("--height", type=int, default=10, help="field height in cells (default 10)")
    up.add_argument("--grid-origin", default="0,0", metavar="X,Y",
                    help="ENU metres of cell (0,0)'s SW corner (default 0,0)")
    up.add_argument("--acceptance-radius", type=float, default=0.3,
                    help="waypoint acceptance radius in metres, at most half a cell (default 0.3)")
    up.add_argument("--speed", type=float, default=1.0, help="speed limit m/s (default 1)")
    up.add_argument("--item-timeout", type=float, default=0.25, help="seconds (default 0.25)")
    up.add_argument("--retries", type=int, default=5, help="mission retries (default 5)")
    up.add_argument("--no-verify", action="store_true", help="skip the read-back comparison")
    up.set_defaults(func=_upload)

    st = sub.add_parser("status", help="wait for the autopilot and print its state")
    _add_link_args(st)
    st.set_defaults(func=_status)


def _bridge(args: argparse.Namespace, **kw) -> VehicleBridge:
    """Validated settings, then the link (an unknown host or a port in use: ValueError)."""
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(name)s: %(message)s")
    check_number("--connect-timeout", args.connect_timeout, 0.0, 3600.0, lo_open=True)
    link = LinkConfig(url=args.url, sysid=args.sysid, compid=args.compid,
                      signing_key_file=args.signing_key)
    return VehicleBridge(BridgeConfig(link=link, param_check="off", **kw)).open()


def _nobody(bridge: VehicleBridge, args: argparse.Namespace, what: str = "") -> str:
    """'no autopilot heard', or who was heard and why none of them was taken."""
    heard = bridge.link.heard()
    link = bridge.link
    if link.connected:
        where = f" at {link.autopilot_address[0]}:{link.autopilot_address[1]}" \
            if link.autopilot_address else ""
        return (f"autopilot {link.target_system}/{link.target_component}{where} on {args.url} "
                f"sent no HOME_POSITION within {args.connect_timeout:g} s")
    if not heard:
        return f"no autopilot heard on {args.url} within {args.connect_timeout:g} s{what}"
    return (f"no autopilot locked on {args.url} within {args.connect_timeout:g} s: heard "
            f"{'; '.join(heard[:3])}{' ...' if len(heard) > 3 else ''}, none with a HEARTBEAT "
            "and streamed telemetry")


def _check_upload_flags(args: argparse.Namespace) -> None:
    """The flags by their own names (the core checks them again as settings)."""
    check_number("--speed", args.speed, 0.0, MAX_SPEED_LIMIT_M_S, lo_open=True)
    check_number("--item-timeout", args.item_timeout, 0.0, 60.0, lo_open=True)
    check_int("--retries", args.retries, 0, 100)
    check_number("--connect-timeout", args.connect_timeout, 0.0, 3600.0, lo_open=True)
    check_number("--altitude", args.altitude, 0.0, 120.0, lo_open=True)
    check_resolution(args.resolution, name="--resolution")
    check_number("--acceptance-radius", args.acceptance_radius, 0.0, args.resolution / 2,
                 lo_open=True)


def _upload(args: argparse.Namespace) -> int:
    _check_upload_flags(args)
    origin = parse_latlon(args.origin, "--origin")
    cells = load_plan_cells(args.plan)
    limits = SafetyLimits(field_width=args.width, field_height=args.height,
                          resolution=args.resolution, origin=_xy(args.grid_origin),
                          max_speed_m_s=args.speed)
    cfg = {"link_mode": "mission", "limits": limits, "origin_lat": origin.lat_deg,
               "origin_lon": origin.lon_deg, "altitude_m": args.altitude,
               "acceptance_radius_m": args.acceptance_radius, "verify_upload": not args.no_verify,
               "mission": MissionTimeouts(item_s=args.item_timeout, retries=args.retries)}
    # user errors before any I/O
    BridgeConfig(link=LinkConfig(url=args.url, sysid=args.sysid, compid=args.compid), **cfg).validate()
    check_number("--connect-timeout", args.connect_timeout, 0.0, 3600.0, lo_open=True)
    # check first: a rejected plan must not even open the link
    verdict = check_cells(limits, cells, args.altitude)
    if not verdict.ok:
        print(verdict.message)
        return 1
    bridge = _bridge(args, **cfg)
    try:
        if not bridge.wait_ready(args.connect_timeout):
            print(_nobody(bridge, args))
            return 1
        out = bridge.submit_plan(cells)
        print(out.message)
        return 0 if out.ok else 1
    finally:
        bridge.close()


def _status(args: argparse.Namespace) -> int:
    bridge = _bridge(args)
    try:
        if not bridge.link.wait_connected(args.connect_timeout):
            print(_nobody(bridge, args))
            return 1
        bridge.wait_ready(2.0)
        st = bridge.status()
        x, y, z = (v + 0.0 for v in st.position_enu)
        link = bridge.link
        where = f" at {link.autopilot_address[0]}:{link.autopilot_address[1]}" \
            if link.autopilot_address else ""
        print(f"autopilot {link.target_system}/{link.target_component}{where}: "
              f"{st.flight_mode}, {'armed' if st.armed else 'disarmed'}")
        print(f"locked on: {link.lock_reason}")
        if not math.isnan(x):
            print(f"position ENU (from home) {x:.2f} {y:.2f} {z:.2f} m, heading {st.heading_enu:.2f} rad")
        if not math.isnan(st.battery_remaining):
            print(f"battery {st.battery_remaining * 100:.0f} % {st.battery_voltage:.2f} V")
        print(f"mission: item {st.mission_current} of {st.mission_total}")
        return 0
    finally:
        bridge.close()
