"""``skypilot mavlink ...``: talk to a PX4 (or ``skypilot sim vehicle``) from a shell.

* ``skypilot mavlink upload --url URL --origin LAT,LON --plan FILE``: check the plan against
  the geofence, upload it as a mission (GLOBAL_RELATIVE_ALT_INT waypoints), read it back and
  compare. Nothing is sent when any cell is outside the field.
* ``skypilot mavlink status --url URL``: wait for the autopilot and print what it reports.
* ``skypilot mavlink arm | takeoff | start | hold | land --url URL``: one command for a person at
  a terminal; the outcome is printed with PX4's own reason on refusal (its texts and events,
  docs/bridge_px4_texts.md). ``arm`` and ``takeoff`` go through the bridge's checks (offboard
  with ``--link-mode offboard``: setpoints stream first; ``takeoff`` climbs in OFFBOARD and hands
  PX4 its own hold, AUTO.LOITER, at the altitude, within 0.1 m); ``start`` flies the mission already on
  the vehicle (AUTO.MISSION, armed if needed); ``hold`` / ``land`` hand PX4 its own mode.
* ``skypilot mavlink setup-signing --key FILE [--new]``: give the autopilot this MAVLink 2
  signing key (SETUP_SIGNING over the still unsigned link; ``--new`` writes a fresh key file
  first); from then on pass ``--signing-key FILE`` (docs/hardening_mavlink.md).
* ``skypilot mavlink fly PLAN --origin LAT,LON``: check, upload (or stream, in offboard) and fly a
  cell plan, printing progress until it completes, fails or Ctrl-C (which holds).

Exit codes: 0 done, 1 the vehicle or the link said no (the message says why), 2 user error,
130 interrupted (the vehicle was told to hold).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import time
from pathlib import Path

from skypilot.errors import RefusedInputError
from skypilot.mavlink.bridge import BridgeConfig, Outcome, VehicleBridge
from skypilot.mavlink.frames import parse_latlon
from skypilot.mavlink.link import LinkConfig
from skypilot.mavlink.mission import MissionTimeouts
from skypilot.mavlink.px4 import MAV_RESULT_ACCEPTED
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
        raise RefusedInputError(f"{path}: not JSON ({exc})") from None
    except RecursionError:
        raise RefusedInputError(f"{path}: JSON nested too deeply") from None
    except OSError as exc:
        raise RefusedInputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    cells = data.get("cells") if isinstance(data, dict) else data
    if not isinstance(cells, list):
        raise RefusedInputError(f"{path}: expected a list of cells or an object with 'cells'")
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
            raise RefusedInputError(f"{path}: cell {i} is not an integer pair: {c!r}") from None
    return out


def _xy(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.split(","))
    except ValueError:
        raise RefusedInputError(f"expected X,Y metres, got {text!r}") from None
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
    p.add_argument("--gcs-heartbeat", action="store_true",
                   help="also heartbeat as a ground station, so that PX4 sends its texts (its "
                        "events come anyway); PX4 then takes us for its GCS: with NAV_DLL_ACT > 0 "
                        "it arms without a real GCS and never sees one lost (docs/bridge_px4_texts.md)")
    p.add_argument("--no-gcs-heartbeat", action="store_false", dest="gcs_heartbeat",
                   help="heartbeat only as an onboard controller (the default)")
    p.add_argument("-v", "--verbose", action="store_true", help="log every protocol step")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("mavlink", help="PX4 over MAVLink: upload a plan, show status")
    sub = p.add_subparsers(dest="mavlink_command", metavar="ACTION")
    sub.required = True

    up = sub.add_parser("upload", help="check a cell plan and upload it as a PX4 mission")
    _add_link_args(up)
    up.add_argument("--plan", required=True, metavar="FILE", help="JSON plan (cells)")
    _add_plan_args(up)
    up.add_argument("--no-verify", action="store_true", help="skip the read-back comparison")
    up.set_defaults(func=_upload)

    st = sub.add_parser("status", help="wait for the autopilot and print its state")
    _add_link_args(st)
    st.set_defaults(func=_status)
    _register_flight(sub)


def _add_plan_args(p: argparse.ArgumentParser) -> None:
    """The field and plan flags that ``upload`` and ``fly`` share."""
    p.add_argument("--origin", required=True, metavar="LAT,LON",
                   help="geodetic position of the field's ENU origin (degrees)")
    p.add_argument("--altitude", type=float, default=0.8, help="metres above home (default 0.8)")
    p.add_argument("--resolution", type=float, default=2.0, help="cell size in metres (default 2)")
    p.add_argument("--width", type=int, default=10, help="field width in cells (default 10)")
    p.add_argument("--height", type=int, default=10, help="field height in cells (default 10)")
    p.add_argument("--grid-origin", default="0,0", metavar="X,Y",
                   help="ENU metres of cell (0,0)'s SW corner (default 0,0)")
    p.add_argument("--acceptance-radius", type=float, default=0.3,
                   help="waypoint acceptance radius in metres, at most half a cell (default 0.3)")
    p.add_argument("--speed", type=float, default=1.0, help="speed limit m/s (default 1)")
    p.add_argument("--item-timeout", type=float, default=0.25, help="seconds (default 0.25)")
    p.add_argument("--retries", type=int, default=5, help="mission retries (default 5)")


def _register_flight(sub: argparse._SubParsersAction) -> None:
    def add(name: str, help_: str, func) -> argparse.ArgumentParser:
        p = sub.add_parser(name, help=help_)
        _add_link_args(p)
        p.set_defaults(func=func)
        return p

    for name in ("arm", "takeoff"):
        p = add(name, f"{name} the vehicle (PX4's reason is printed on refusal)", _single)
        p.add_argument("--link-mode", choices=("mission", "offboard"), default="mission",
                       help="mission: PX4's own modes (default); offboard: stream setpoints first")
        p.add_argument("--arm-timeout", type=float, default=0.0,
                       help="wait up to this many seconds for PX4 to allow arming, retrying "
                            "(default 0: one try, PX4's reason at once)")
    add("start", "fly the mission on the vehicle (AUTO.MISSION; arms if needed)", _start_mission)
    add("hold", "hold position (PX4 AUTO.LOITER)", _single)
    add("land", "land where the vehicle is (PX4 AUTO.LAND)", _single)
    sub.choices["takeoff"].add_argument("--altitude", type=float, default=2.5,
                                        help="metres above home (default 2.5)")
    fly = add("fly", "check and fly a cell plan, printing progress", _fly)
    fly.add_argument("plan", metavar="PLAN", help="JSON plan (cells)")
    _add_plan_args(fly)
    fly.add_argument("--link-mode", choices=("mission", "offboard"), default="mission",
                     help="fly as a PX4 mission (default) or cell by cell in OFFBOARD")
    fly.add_argument("--timeout", type=float, default=600.0,
                     help="give up (and hold) after this many seconds of flight (default 600)")
    fly.add_argument("--land", action="store_true", help="land when the plan is complete")
    sig = add("setup-signing", "give the autopilot a MAVLink 2 signing key (SETUP_SIGNING)",
              _setup_signing)
    sig.add_argument("--key", required=True, metavar="FILE",
                     help="the key file (64 hex digits, 32 bytes, or a passphrase)")
    sig.add_argument("--new", action="store_true", help="write a fresh random key to FILE first")


def _bridge(args: argparse.Namespace, **kw) -> VehicleBridge:
    """Validated settings, then the link (an unknown host or a port in use: ValueError)."""
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(name)s: %(message)s")
    check_number("--connect-timeout", args.connect_timeout, 0.0, 3600.0, lo_open=True)
    link = _link_config(args)
    if args.mavlink_command not in ("takeoff", "fly", "upload"):
        # no flight at the bridge's altitude: its height-source check would only be noise
        kw.setdefault("height_policy", "off")
    return VehicleBridge(BridgeConfig(link=link, param_check="off", **kw)).open()


def _link_config(args: argparse.Namespace) -> LinkConfig:
    return LinkConfig(url=args.url, sysid=args.sysid, compid=args.compid,
                      signing_key_file=args.signing_key,
                      gcs_heartbeat=getattr(args, "gcs_heartbeat", False))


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


def _plan_config(args: argparse.Namespace, link_mode: str) -> tuple[dict, list[tuple[int, int]]]:
    """The bridge settings and the plan's cells from the plan flags, every user error (flags,
    plan file, a plan outside the field) raised or refused before any I/O."""
    _check_upload_flags(args)
    origin = parse_latlon(args.origin, "--origin")
    cells = load_plan_cells(args.plan)
    limits = SafetyLimits(field_width=args.width, field_height=args.height,
                          resolution=args.resolution, origin=_xy(args.grid_origin),
                          max_speed_m_s=args.speed)
    cfg = {"link_mode": link_mode, "limits": limits, "origin_lat": origin.lat_deg,
           "origin_lon": origin.lon_deg, "altitude_m": args.altitude,
           "acceptance_radius_m": args.acceptance_radius,
           "verify_upload": not getattr(args, "no_verify", False),
           "mission": MissionTimeouts(item_s=args.item_timeout, retries=args.retries)}
    BridgeConfig(link=_link_config(args), **cfg).validate()
    return cfg, cells


def _upload(args: argparse.Namespace) -> int:
    cfg, cells = _plan_config(args, "mission")
    # check first: a rejected plan must not even open the link
    verdict = check_cells(cfg["limits"], cells, args.altitude)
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
            heading = (f"{st.heading_enu:.2f} rad" if math.isfinite(st.heading_enu)
                       else "unknown (no ATTITUDE yet: PX4 sends none until its estimator is ready)")
            print(f"position ENU (from home) {x:.2f} {y:.2f} {z:.2f} m, heading {heading}")
        else:
            print("position unknown: no HOME_POSITION yet, or the autopilot has no horizontal "
                  "position yet (PX4's walks off until ESTIMATOR_STATUS reports one)")
        if not math.isnan(st.battery_remaining):
            print(f"battery {st.battery_remaining * 100:.0f} % {st.battery_voltage:.2f} V")
        print(f"mission: item {st.mission_current} of {st.mission_total}")
        return 0
    finally:
        bridge.close()


# --- flying from a terminal ------------------------------------------------------------------

def _ready_bridge(args: argparse.Namespace, **kw) -> VehicleBridge | None:
    """An open bridge with the autopilot ready (link, home, position), or None (said why)."""
    bridge = _bridge(args, **kw)
    if bridge.wait_ready(args.connect_timeout):
        return bridge
    print(_nobody(bridge, args))
    bridge.close()
    return None


def _single(args: argparse.Namespace) -> int:
    """arm / takeoff / hold / land: one bridge action, its outcome printed."""
    kw: dict = {}
    if hasattr(args, "link_mode"):
        check_number("--arm-timeout", args.arm_timeout, 0.0, 3600.0)
        kw = {"link_mode": args.link_mode, "arm_timeout_s": args.arm_timeout}
    if args.mavlink_command == "takeoff":
        check_number("--altitude", args.altitude, 0.0, 120.0, lo_open=True)
    bridge = _ready_bridge(args, **kw)
    if bridge is None:
        return 1
    try:
        action = {"arm": bridge.arm, "hold": bridge.hold, "land": bridge.land,
                  "takeoff": lambda: _takeoff_and_hold(bridge, args.altitude)}[args.mavlink_command]
        out = action()
        print(out.message)
        return 0 if out.ok else 1
    finally:
        bridge.close()


HOLD_BAND_M = 0.1  # the terminal take-off hands PX4 its hold this close to the altitude
HOLD_SETTLE_S = 10.0  # at most this long after the climb's 0.3 m band


def _takeoff_and_hold(bridge: VehicleBridge, altitude_m: float, climb_timeout_s: float = 60.0) -> Outcome:
    """Take off (in OFFBOARD, either link mode: PX4's AUTO.TAKEOFF let its height estimate run
    away on SIH with GPS off, docs/px4_mission_mode.md session 19), then, at the altitude, hand
    PX4 its own hold (AUTO.LOITER): the OFFBOARD setpoints last only while this process streams
    them, and once the command exited PX4 took their end for an offboard loss and landed the
    vehicle (f0eedec). A take-off that does not climb in ``climb_timeout_s`` is landed."""
    out = bridge.takeoff(altitude_m)
    if not out.ok:
        return out
    if not bridge.wait_climbed(climb_timeout_s):
        landed = bridge.land()
        return Outcome(False, f"{out.message}: not at {bridge.takeoff_altitude_m:.2f} m within "
                              f"{climb_timeout_s:g} s; {landed.message}")
    # wait_climbed's 0.3 m band is a climb that worked (the mission start's test), not the
    # altitude: AUTO.LOITER holds where the switch finds the vehicle, and one handed over in
    # that band held 0.28 m low (cc38, load 10). The setpoints still stream: let it arrive
    at = _settled_height(bridge, bridge.takeoff_altitude_m, HOLD_BAND_M, HOLD_SETTLE_S)
    held = bridge.hold()
    return Outcome(held.ok, f"{out.message}; at {bridge.takeoff_altitude_m:.2f} m ({at}): "
                            f"{held.message} (PX4 holds there on its own)")


def _settled_height(bridge: VehicleBridge, altitude_m: float, band_m: float, timeout_s: float) -> str:
    """Wait (bounded) until every height the vehicle reports is within ``band_m`` of
    ``altitude_m``; say where it is (the hold still comes at the deadline: it has climbed)."""
    deadline = time.monotonic() + timeout_s
    while True:
        heights = [h for h in bridge.heights().values() if math.isfinite(h)]
        if heights and max(abs(h - altitude_m) for h in heights) <= band_m:
            return f"height {min(heights):.2f} m"
        if time.monotonic() >= deadline:
            shown = f"{min(heights):.2f} m" if heights else "unknown"
            return f"height {shown}: not within {band_m:g} m after {timeout_s:g} s"
        time.sleep(0.02)


def _start_mission(args: argparse.Namespace) -> int:
    """Fly the mission already on the vehicle: AUTO.MISSION, then arm if disarmed (PX4 takes
    off on its own in mission mode)."""
    bridge = _ready_bridge(args)
    if bridge is None:
        return 1
    try:
        cmds = bridge.commands
        res = cmds.set_mode("mission")
        print(_said("mission mode", res))
        if res.result != MAV_RESULT_ACCEPTED:
            return 1
        if not bridge.status().armed:
            res = cmds.arm()
            print(_said("arm", res))
            if res.result != MAV_RESULT_ACCEPTED:
                return 1
        return 0
    finally:
        bridge.close()


def _said(what: str, res) -> str:
    text = f"{what}: {res.result_name}"
    return text + (f" ({' | '.join(res.status_text)})" if res.status_text else "")


def _fly(args: argparse.Namespace) -> int:
    check_number("--timeout", args.timeout, 0.0, 86400.0, lo_open=True)
    cfg, cells = _plan_config(args, args.link_mode)
    verdict = check_cells(cfg["limits"], cells, args.altitude)
    if not verdict.ok:
        print(verdict.message)
        return 1
    bridge = _ready_bridge(args, **cfg)
    if bridge is None:
        return 1
    try:
        for step in (lambda: bridge.submit_plan(cells), bridge.start):
            out = step()
            print(out.message, flush=True)
            if not out.ok:
                return 1
        return _watch(bridge, len(cells), args)
    except KeyboardInterrupt:
        print(f"interrupted: {bridge.hold().message}")
        return 130
    finally:
        bridge.close()


def _watch(bridge: VehicleBridge, total: int, args: argparse.Namespace) -> int:
    """Print progress until the plan completes (0), the bridge stops flying it (1) or the
    timeout (1, the vehicle told to hold)."""
    deadline = time.monotonic() + args.timeout
    shown = (-1, "")
    while time.monotonic() < deadline:
        st = bridge.status()
        if (st.cells_reached, st.status_text) != shown:
            shown = (st.cells_reached, st.status_text)
            print(f"{st.cells_reached}/{total} cells  {st.flight_mode}  {st.status_text}", flush=True)
        if "plan complete" in st.status_text or st.cells_reached >= total:
            if args.land:
                print(bridge.land().message)
            return 0
        if not st.plan_active and (st.fault or st.failsafe or st.geofence_breach or st.link_lost):
            print(f"plan stopped: {st.status_text}")
            return 1
        time.sleep(0.2)
    print(f"timeout after {args.timeout:g} s: {bridge.hold().message}")
    return 1


def _setup_signing(args: argparse.Namespace) -> int:
    """Write a key (``--new``), connect unsigned, send SETUP_SIGNING to the autopilot."""
    from skypilot.mavlink.codec import load_signing_key
    from skypilot.mavlink.signing import send_setup_signing, write_new_key
    if args.signing_key:
        raise RefusedInputError("--signing-key: setup-signing talks to an autopilot that has no key yet; "
                                "give the key with --key")
    key = write_new_key(args.key) if args.new else load_signing_key(args.key)
    bridge = _bridge(args)
    try:
        if not bridge.link.wait_connected(args.connect_timeout):
            print(_nobody(bridge, args))
            return 1
        send_setup_signing(bridge.link, key)
        link = bridge.link
        print(f"SETUP_SIGNING sent to autopilot {link.target_system}/{link.target_component}; "
              f"on PX4 set MAV_SIGN_CFG 2 (sign always) and reconnect with --signing-key {args.key}")
        return 0
    finally:
        bridge.close()
