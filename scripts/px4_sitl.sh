#!/usr/bin/env bash
# Real PX4 SITL for Skypilot: PX4's SIH quadrotor (physics inside PX4, no Gazebo), headless.
#
#   PX4_DIR=/path/to/PX4-Autopilot scripts/px4_sitl.sh build
#   scripts/px4_sitl.sh run  [-i N] [--range-height] [--vision] [-p NAME=VALUE]... [--timeout S]
#   scripts/px4_sitl.sh stop [-i N]
#   scripts/px4_sitl.sh status [-i N]
#
# build: configures and builds px4_sitl_$PX4_LABEL in $PX4_DIR/build (idempotent: a second run
#   only re-runs ninja). The tree must hold its submodules (mavlink, pymavlink, libevents,
#   GPSDrivers, heatshrink) and a tag that `git describe` reads as vX.Y.Z; docs/px4.md says how.
# run: starts instance N (default 0) from a fresh state (no saved parameters, no dataman) with
#   home at the centre of cell (0, 0) of config/maps/sample_field.yaml (the demo's origin), and
#   returns once PX4's onboard MAVLink link sends to UDP 14540+N (connect with
#   udpin:0.0.0.0:$((14540+N))). MAV_SYS_ID is N+1. -p sets a parameter during PX4's start-up,
#   before the estimator starts; --range-height is -p EKF2_HGT_REF=2 -p EKF2_RNG_CTRL=2 (the
#   range finder as height reference); --vision is -p EKF2_EV_CTRL=5 -p EKF2_GPS_CTRL=0
#   -p EKF2_EV_DELAY=10 -p EKF2_EVP_NOISE=0.05 -p EKF2_IMU_CTRL=3 -p EKF2_HEAD_NOISE=0.05
#   -p MPC_TKO_RAMP_T=0.5 -p MPC_THR_HOVER=0.56 -p EKF2_EVV_GATE=6 (PX4 flies on the companion's pose, sent by the
#   bridge with vision on: docs/px4_vision.md). The port is free again when run returns.
# stop: ends instance N (its process group) and waits until it has gone.
#
# Environment: PX4_DIR (source tree), PX4_LABEL (default sih), PX4_SITL_DIR (a build directory
#   build/px4_sitl_<label>; default $PX4_DIR/build/px4_sitl_$PX4_LABEL), PX4_PYTHON (python with
#   PX4's build modules; default python3), PX4_JOBS (ninja -j, default 2), PX4_STATE_DIR (default
#   /tmp/skypilot-px4; instance N runs in $PX4_STATE_DIR/N and logs to px4.log there),
#   PX4_HOME_LAT / PX4_HOME_LON (1e-7 degrees, integers), PX4_NICE (PX4's nice value, e.g. -10
#   as root on a loaded machine; default unchanged).
set -eo pipefail

LABEL=${PX4_LABEL:-sih}
STATE_ROOT=${PX4_STATE_DIR:-/tmp/skypilot-px4}
# Centre of cell (0, 0) of the sample field: ENU (1, 1) m from the demo's origin 47.397742, 8.545594.
HOME_LAT=${PX4_HOME_LAT:-473977510}
HOME_LON=${PX4_HOME_LON:-85456073}

die() { echo "px4_sitl: $*" >&2; exit 1; }

# Modules that need a submodule this recipe leaves out (uxrce_dds_client: Micro-XRCE-DDS;
# gyro_fft: a CMSIS source) or Gazebo, and vehicle types a quadrotor does not use (compile time).
# replay stays: the start-up script ends with `replay trystart` and PX4 exits without it.
label_config() {
    cat <<'EOF'
# CONFIG_MODULES_UXRCE_DDS_CLIENT is not set
# CONFIG_MODULES_SIMULATION_GZ_BRIDGE is not set
# CONFIG_MODULES_GYRO_FFT is not set
# CONFIG_MODULES_FW_ATT_CONTROL is not set
# CONFIG_MODULES_FW_AUTOTUNE_ATTITUDE_CONTROL is not set
# CONFIG_MODULES_FW_POS_CONTROL is not set
# CONFIG_FIGURE_OF_EIGHT is not set
# CONFIG_MODULES_FW_RATE_CONTROL is not set
# CONFIG_MODULES_ROVER_ACKERMANN is not set
# CONFIG_MODULES_ROVER_POS_CONTROL is not set
# CONFIG_MODULES_DIFFERENTIAL_DRIVE is not set
# CONFIG_MODULES_UUV_ATT_CONTROL is not set
# CONFIG_MODULES_UUV_POS_CONTROL is not set
# CONFIG_MODULES_VTOL_ATT_CONTROL is not set
# CONFIG_MODULES_AIRSHIP_ATT_CONTROL is not set
# CONFIG_MODULES_LOCAL_POSITION_ESTIMATOR is not set
# CONFIG_MODULES_ATTITUDE_ESTIMATOR_Q is not set
# CONFIG_EXAMPLES_DYN_HELLO is not set
# CONFIG_EXAMPLES_FAKE_GPS is not set
# CONFIG_EXAMPLES_FAKE_IMU is not set
# CONFIG_EXAMPLES_FAKE_MAGNETOMETER is not set
# CONFIG_EXAMPLES_HELLO is not set
# CONFIG_EXAMPLES_PX4_MAVLINK_DEBUG is not set
# CONFIG_EXAMPLES_PX4_SIMPLE_APP is not set
# CONFIG_EXAMPLES_WORK_ITEM is not set
EOF
}

# One line per submodule: its path and a file that exists once it is checked out.
SUBMODULES=(
    "src/modules/mavlink/mavlink message_definitions/v1.0/common.xml"
    "src/modules/mavlink/mavlink/pymavlink tools/mavgen.py"
    "src/lib/events/libevents libs/cpp/parse/parser.cpp"
    "src/drivers/gps/devices src/gps_helper.h"
    "src/lib/heatshrink/heatshrink heatshrink_decoder.c"
)

need_tool() { command -v "$1" >/dev/null 2>&1 || die "missing tool '$1' ($2)"; }

cmd_build() {
    [ -n "$PX4_DIR" ] || die "PX4_DIR is not set: point it at a PX4-Autopilot source tree"
    [ -f "$PX4_DIR/CMakeLists.txt" ] && [ -d "$PX4_DIR/boards/px4/sitl" ] \
        || die "PX4_DIR=$PX4_DIR is not a PX4-Autopilot source tree (no CMakeLists.txt / boards/px4/sitl)"
    local entry path marker
    for entry in "${SUBMODULES[@]}"; do
        path=${entry%% *}; marker=${entry#* }
        [ -f "$PX4_DIR/$path/$marker" ] \
            || die "submodule $path is missing in $PX4_DIR (check out the commit 'git ls-tree HEAD $path' names)"
    done
    need_tool cmake "apt-get install cmake"
    need_tool ninja "apt-get install ninja-build"
    need_tool g++ "apt-get install g++"
    need_tool xxd "apt-get install xxd"
    need_tool git "apt-get install git"
    local py=${PX4_PYTHON:-python3}
    need_tool "$py" "set PX4_PYTHON to a python with PX4's build modules"
    "$py" -c 'import em, jinja2, yaml, jsonschema, kconfiglib, genmsg, packaging' 2>/dev/null \
        || die "$py lacks PX4's build modules: pip install empy==3.3.4 jinja2 pyyaml jsonschema kconfiglib pyros-genmsg packaging future numpy toml psutil pymavlink lxml"
    git -C "$PX4_DIR" describe --tags 2>/dev/null | grep -Eq '^v[0-9]+\.[0-9]+\.[0-9]+' \
        || die "'git describe --tags' in $PX4_DIR gives no vX.Y.Z tag (PX4's cmake needs one: git tag v1.15.0-dev)"

    local label_file="$PX4_DIR/boards/px4/sitl/$LABEL.px4board"
    # Written only when it differs, so a rebuild does not reconfigure.
    if [ "$LABEL" != default ] && ! label_config | cmp -s - "$label_file" 2>/dev/null; then
        label_config >"$label_file"
    fi
    local build="$PX4_DIR/build/px4_sitl_$LABEL"
    export GIT_SUBMODULES_ARE_EVIL=1   # PX4's cmake would run `git submodule update` otherwise
    if [ ! -f "$build/build.ninja" ]; then
        cmake -S "$PX4_DIR" -B "$build" -G Ninja -DCONFIG="px4_sitl_$LABEL" \
            -DPYTHON_EXECUTABLE="$(command -v "$py")" || die "cmake failed for px4_sitl_$LABEL (see above)"
    fi
    ninja -j "${PX4_JOBS:-2}" -C "$build" || die "ninja failed in $build (see above)"
    [ -x "$build/bin/px4" ] || die "the build finished without $build/bin/px4"
    echo "px4_sitl: built $build (run: PX4_SITL_DIR=$build scripts/px4_sitl.sh run)"
}

build_dir() {
    local dir=${PX4_SITL_DIR:-}
    if [ -z "$dir" ]; then
        [ -n "$PX4_DIR" ] || die "set PX4_SITL_DIR to a PX4 SITL build directory (or PX4_DIR to its source tree)"
        dir="$PX4_DIR/build/px4_sitl_$LABEL"
    fi
    [ -x "$dir/bin/px4" ] && [ -d "$dir/etc" ] \
        || die "no PX4 SITL build in $dir (bin/px4 and etc/ missing): run 'scripts/px4_sitl.sh build' first"
    echo "$dir"
}

instance_pid() {
    local pidfile="$STATE_ROOT/$1/px4.pid" pid
    [ -f "$pidfile" ] || return 1
    pid=$(cat "$pidfile")
    kill -0 "$pid" 2>/dev/null || return 1
    echo "$pid"
}

cmd_stop() {
    local n=$1 pid
    pid=$(instance_pid "$n") || { echo "px4_sitl: instance $n is not running"; return 0; }
    kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true
    local i
    for i in $(seq 50); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
        kill -KILL -- "-$pid" 2>/dev/null || kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$STATE_ROOT/$n/px4.pid" "/tmp/px4_lock-$n"
    echo "px4_sitl: instance $n stopped"
}

# Waits until a MAVLink datagram arrives on UDP $1 (PX4 sends there once its link is up).
wait_port() {
    python3 - "$1" "$2" "$3" <<'EOF'
import socket, sys, time, os
port, timeout, pid = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
try:
    sock.bind(("0.0.0.0", port))
except OSError as exc:
    sys.exit(f"px4_sitl: UDP {port} is taken ({exc.strerror}): another PX4 link or bridge holds it")
sock.settimeout(0.5)
deadline = time.monotonic() + timeout
while time.monotonic() < deadline:
    try:
        data = sock.recv(2048)
    except socket.timeout:
        try:
            os.kill(pid, 0)
        except OSError:
            sys.exit("px4_sitl: PX4 exited during start-up")
        continue
    if data[:1] in (b"\xfd", b"\xfe"):
        sys.exit(0)
sys.exit(f"px4_sitl: no MAVLink on UDP {port} within {timeout:g} s")
EOF
}

cmd_run() {
    local n=$1 timeout=$2; shift 2
    local build; build=$(build_dir)
    [[ $n =~ ^[0-9]$ ]] || die "instance must be 0-9 (ports 14540+N), got '$n'"
    if instance_pid "$n" >/dev/null; then
        die "instance $n is already running (scripts/px4_sitl.sh stop -i $n)"
    fi
    local state="$STATE_ROOT/$n"
    rm -rf "$state" && mkdir -p "$state/hooks"
    rm -f "/tmp/px4_lock-$n"
    # PX4's rcS sources px4-rc.params from PATH after the airframe and before the estimator:
    # the place for parameters that must hold from the estimator's first update.
    local p
    : >"$state/hooks/px4-rc.params"
    for p in "$@"; do
        [[ $p =~ ^[A-Z0-9_]+=[-0-9.]+$ ]] || die "parameter '$p' is not NAME=NUMBER"
        echo "param set ${p%%=*} ${p#*=}" >>"$state/hooks/px4-rc.params"
    done
    (
        cd "$state"
        export PATH="$state/hooks:$PATH" PX4_SYS_AUTOSTART=10040 PX4_SIMULATOR=sihsim \
            PX4_SIM_MODEL=sihsim_quadx PX4_HOME_LAT="$HOME_LAT" PX4_HOME_LON="$HOME_LON"
        # PX4_NICE: PX4's scheduling priority (an autopilot has its own CPU in reality; on a
        # shared machine PX4_NICE=-10 keeps its lockstep at real time under load, as root)
        exec ${PX4_NICE:+nice -n "$PX4_NICE"} setsid "$build/bin/px4" -d -i "$n" -w "$state" "$build/etc" >"$state/px4.log" 2>&1 </dev/null
    ) &
    echo $! >"$state/px4.pid"
    if ! wait_port $((14540 + n)) "$timeout" "$!"; then
        tail -n 5 "$state/px4.log" >&2 || true
        cmd_stop "$n" >/dev/null
        die "instance $n did not come up (log: $state/px4.log)"
    fi
    echo "px4_sitl: instance $n up (pid $(cat "$state/px4.pid"), MAVLink udpin:0.0.0.0:$((14540 + n)), log $state/px4.log)"
}

main() {
    local cmd=${1:-}; shift || true
    local n=0 timeout=60 params=()
    while [ $# -gt 0 ]; do
        case $1 in
            -i) n=${2:?-i needs an instance number}; shift 2 ;;
            -p) params+=("${2:?-p needs NAME=VALUE}"); shift 2 ;;
            --range-height) params+=(EKF2_HGT_REF=2 EKF2_RNG_CTRL=2); shift ;;
            # the companion's localizer as PX4's position (docs/px4_vision.md): vision horizontal
            # position and velocity (EKF2_EV_CTRL 5; PX4 fuses a velocity only when ODOMETRY carries
            # one, vision_velocity), never its height, GPS lat/lon off, the link delay (the bridge carries a pose to the send
            # instant: vision_carry_forward), its variance floor; and gravity
            # fusion off (EKF2_IMU_CTRL 3): on SIH the vehicle on the ground is never "at rest", so
            # with it EKF2 levels without its fake position, dead-reckons for 20-30 s at up to
            # 24 m/s, and then refuses the vision samples against that velocity (measured); and the
            # magnetometer's heading trusted (EKF2_HEAD_NOISE 0.05 rad, SIH's is clean): the radar
            # localizer takes PX4's yaw, and with 0.3 PX4's yaw followed the poses made with it,
            # 45 deg off in 60 s on the ground, the poses 6 m off (s15 v1); and a take-off thrust ramp
            # of 0.5 s (MPC_TKO_RAMP_T, 3 s by default): with GPS off nothing holds PX4's height once
            # the land detector says airborne and the range (0 on the ground) drops out, the estimate
            # climbed 0.3 m/s while the vehicle sat, and the controller cut the thrust (s15 v8); and
            # the hover thrust's feed-forward above SIH's lift-off thrust (MPC_THR_HOVER 0.56, 0.5 by
            # default): SIH's ground holds the quad until thrust 0.53-0.57 (s15 v9, v12), its hover in
            # flight is 0.49 (PX4's hover estimator learns it after lift-off); at 0.5 the take-off
            # thrust peaked at 0.50 while EKF2's vz ran to -0.3 m/s and the quad never lifted (s15 v5,
            # v8, v10, v11, v13); with 0.56 every take-off lifted at once (s15 v14, v15); and the vision
            # velocity's gate at 6 SD (EKF2_EVV_GATE, 3 by default): after a 1.4 s gap PX4's own velocity was
            # 1.8 m/s off and for 3 s it rejected poses and velocities within 0.1 m/s of SIH's truth, until
            # its 1 s "fusion failing" resets (s18 P2 s6, 0.53 m into the no-fly cell; not flown before)
            --vision) params+=(EKF2_EV_CTRL=5 EKF2_GPS_CTRL=0 EKF2_EV_DELAY=10 EKF2_EVP_NOISE=0.05 EKF2_IMU_CTRL=3
                               EKF2_HEAD_NOISE=0.05 MPC_TKO_RAMP_T=0.5 MPC_THR_HOVER=0.56 EKF2_EVV_GATE=6); shift ;;
            --timeout) timeout=${2:?--timeout needs seconds}; shift 2 ;;
            *) die "unknown option '$1' (see the head of $0)" ;;
        esac
    done
    case $cmd in
        build) cmd_build ;;
        run) cmd_run "$n" "$timeout" "${params[@]}" ;;
        stop) cmd_stop "$n" ;;
        status) if pid=$(instance_pid "$n"); then echo "px4_sitl: instance $n running (pid $pid)"; else echo "px4_sitl: instance $n not running"; exit 1; fi ;;
        *) die "usage: $0 build | run [-i N] [--range-height] [--vision] [-p NAME=VALUE]... | stop [-i N] | status [-i N]" ;;
    esac
}

main "$@"
