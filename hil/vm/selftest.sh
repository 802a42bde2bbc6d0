#!/usr/bin/env bash
# Self-test of the vcan VM runner (hil/vm/vm.py).
#
#   hil/vm/selftest.sh          run on the host: boots the VM a few times, checks
#                               vcan0, candump -l into an --rw dir, Python AF_CAN,
#                               exit-code propagation, timeout, cache reuse.
#   (PIL_IN_VM=1) selftest.sh --guest OUTDIR
#                               the part that runs inside the VM (called by the host part)
#
# Exit 0 when everything passed. Prints timings.
set -u
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
VM="$HERE/vm.py"
PY="${PYTHON:-python3}"

# --------------------------------------------------------------------------
# Guest part
# --------------------------------------------------------------------------
if [ "${1:-}" = "--guest" ]; then
    OUT="$2"
    fails=0
    ok()   { echo "GUEST PASS: $*"; }
    bad()  { echo "GUEST FAIL: $*"; fails=$((fails + 1)); }

    [ "${PIL_IN_VM:-}" = 1 ] && ok "PIL_IN_VM=1" || bad "PIL_IN_VM is '${PIL_IN_VM:-}'"
    [ "${PIL_SELFTEST_TOKEN:-}" = passed-through ] && ok "PIL_* variables passed through" \
        || bad "PIL_SELFTEST_TOKEN not passed through"
    [ "$(pwd)" = "$PIL_SELFTEST_CWD" ] && ok "working directory $(pwd)" \
        || bad "cwd is $(pwd), expected $PIL_SELFTEST_CWD"
    echo "guest kernel: $(uname -r)"

    # 1. vcan0 exists and is a vcan device
    details="$(ip -details link show vcan0 2>&1)"
    echo "$details"
    if echo "$details" | grep -q 'link/can' && echo "$details" | grep -qw vcan \
        && echo "$details" | grep -q 'UP'; then
        ok "ip -details link show vcan0: vcan device, up"
    else
        bad "vcan0 missing or not a vcan device"
    fi

    # 2. candump -l records a frame sent with cansend into the --rw dir
    cd "$OUT" || exit 99
    candump -l -n 1 -T 10000 vcan0 &
    cpid=$!
    for _ in $(seq 1 100); do            # resend until candump has bound and got it
        cansend vcan0 123#DEADBEEF
        sleep 0.1
        kill -0 "$cpid" 2>/dev/null || break
    done
    wait "$cpid"; crc=$?
    log="$(ls candump-*.log 2>/dev/null | head -n1)"
    if [ "$crc" = 0 ] && [ -n "$log" ] && grep -q 'vcan0 123#DEADBEEF' "$log"; then
        ok "candump -l wrote $log: $(cat "$log")"
    else
        bad "candump (rc $crc) log '${log}' lacks the frame"
    fi
    cd - >/dev/null

    # 3. Python AF_CAN raw socket: send on one socket, receive on another (classic + FD)
    if "$PY" - "$OUT/pycan.txt" <<'EOF'
import socket, struct, sys
fmt = "=IB3x8s"
tx = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
rx = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
rx.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
tx.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
tx.bind(("vcan0",)); rx.bind(("vcan0",)); rx.settimeout(5)
tx.send(struct.pack(fmt, 0x321, 4, b"\x01\x02\x03\x04".ljust(8, b"\0")))
cid, dlc, data = struct.unpack(fmt, rx.recv(72))
assert (cid, dlc, data[:dlc]) == (0x321, 4, b"\x01\x02\x03\x04"), (cid, dlc, data)
fd = struct.pack("=IBBxx64s", 0x80000000 | 0x1ABCDE, 64, 0, bytes(range(64)))
tx.send(fd)
got = rx.recv(72)
gid, glen, _flags, gdata = struct.unpack("=IBBxx64s", got)   # kernel may set CANFD_FDF in flags
assert len(got) == 72 and (gid, glen, gdata) == (0x80000000 | 0x1ABCDE, 64, bytes(range(64))), got
line = f"AF_CAN ok: classic {cid:03X}#{data[:dlc].hex().upper()}, FD 64-byte frame"
open(sys.argv[1], "w").write(line + "\n")
print(line)
EOF
    then ok "python AF_CAN raw socket send/receive"; else bad "python AF_CAN"; fi

    # 4. the host root is read-only, the --rw dir is writable
    if touch "$HERE/.selftest-write-probe" 2>/dev/null; then
        rm -f "$HERE/.selftest-write-probe"; bad "repo is writable inside the VM"
    else ok "repo is read-only inside the VM"; fi
    echo written-in-vm > "$OUT/rw-probe.txt" && ok "--rw dir writable" || bad "--rw dir not writable"
    echo "this line goes to stderr" >&2

    [ "$fails" = 0 ] && echo "GUEST ALL PASSED" || echo "GUEST FAILURES: $fails"
    exit "$fails"
fi

# --------------------------------------------------------------------------
# Host part
# --------------------------------------------------------------------------
fails=0
pass() { echo "PASS: $*"; }
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
now()  { date +%s.%N; }
dt()   { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

OUT="$(mktemp -d /tmp/pil-vm-selftest.XXXXXX)"
LOGS="$(mktemp -d /tmp/pil-vm-selftest-logs.XXXXXX)"
trap 'rm -rf "$OUT" "$LOGS"' EXIT

echo "== preparing cache (first run downloads the kernel)"
"$PY" "$VM" --prepare || { echo "FAIL: cache preparation"; exit 1; }

echo "== 1. main check in the VM (vcan0, candump -l, AF_CAN, read-only root)"
export PIL_SELFTEST_TOKEN=passed-through PIL_SELFTEST_CWD="$PWD"
t0=$(now)
"$PY" "$VM" --timeout 300 --rw "$OUT" -- bash "$HERE/selftest.sh" --guest "$OUT" \
    >"$LOGS/out" 2>"$LOGS/err"
rc=$?
t1=$(now)
cat "$LOGS/out"; sed 's/^/  stderr| /' "$LOGS/err"
[ "$rc" = 0 ] && pass "guest checks (vm.py exit 0)" || fail "guest checks: vm.py exit $rc"
grep -q '^GUEST ALL PASSED' "$LOGS/out" && pass "guest reported all passed" || fail "guest summary missing"
grep -q '^this line goes to stderr$' "$LOGS/err" && pass "command stderr reaches vm.py stderr" \
    || fail "command stderr not seen"
grep -q 'this line goes to stderr' "$LOGS/out" && fail "stderr leaked into stdout" || pass "stdout/stderr kept apart"
grep -qiE 'vm: (fetching|building)' "$LOGS/err" && fail "cache was rebuilt on a warm call" \
    || pass "warm call did not re-download or rebuild"
grep -q 'Linux version\|reboot: Power down' "$LOGS/out" "$LOGS/err" && fail "kernel noise in the output" \
    || pass "no kernel noise in the command output"
boot="$(sed -n 's/^vm: booted in \([0-9.]*\) s.*/\1/p' "$LOGS/err")"
cmdt="$(sed -n 's/^vm: command exited [0-9]* in \([0-9.]*\) s.*/\1/p' "$LOGS/err")"

log="$(ls "$OUT"/candump-*.log 2>/dev/null | head -n1)"
if [ -n "$log" ] && grep -q 'vcan0 123#DEADBEEF' "$log"; then
    pass "candump log visible on the host: $(basename "$log"): $(cat "$log")"
else
    fail "candump log missing on the host (dir: $(ls "$OUT"))"
fi
grep -q 'AF_CAN ok' "$OUT/pycan.txt" 2>/dev/null && pass "AF_CAN result on the host: $(cat "$OUT/pycan.txt")" \
    || fail "AF_CAN result missing on the host"
grep -q written-in-vm "$OUT/rw-probe.txt" 2>/dev/null && pass "file written in the VM visible on the host" \
    || fail "rw probe missing"

echo "== 2. exit codes propagate"
"$PY" "$VM" --timeout 120 -- false 2>"$LOGS/err2"; rc=$?
[ "$rc" = 1 ] && pass "'false' -> exit 1" || { fail "'false' gave $rc"; cat "$LOGS/err2"; }
"$PY" "$VM" --timeout 120 -- sh -c 'exit 42' 2>"$LOGS/err3"; rc=$?
[ "$rc" = 42 ] && pass "'exit 42' -> exit 42" || { fail "'exit 42' gave $rc"; cat "$LOGS/err3"; }

echo "== 3. timeout -> 124 and qemu killed"
t2=$(now)
"$PY" "$VM" --timeout 15 -- sleep 600 2>"$LOGS/err4"; rc=$?
t3=$(now)
[ "$rc" = 124 ] && pass "timeout -> exit 124 after $(dt "$t2" "$t3") s" || { fail "timeout gave $rc"; cat "$LOGS/err4"; }
qpid="$(sed -n 's/.*killed qemu (pid \([0-9]*\)).*/\1/p' "$LOGS/err4")"
if [ -n "$qpid" ] && ! kill -0 "$qpid" 2>/dev/null; then
    pass "qemu pid $qpid is gone"
else
    fail "qemu pid '${qpid}' still running or unknown"
fi

echo
echo "Timing (main check): boot to command start ${boot:-?} s, command ${cmdt:-?} s, total wall $(dt "$t0" "$t1") s"
if [ "$fails" = 0 ]; then echo "SELFTEST PASSED"; exit 0; else echo "SELFTEST FAILED ($fails)"; exit 1; fi
