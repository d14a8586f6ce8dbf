#!/bin/sh
# SPDX-License-Identifier: MIT
# Runs a command on a kernel with SocketCAN and vcan interfaces, and exits with its status.
#
#   tools/uml/run-in-uml.sh [--vcan N] [--timeout SECONDS] [--mem SIZE] -- COMMAND [ARG...]
#
# Where the host kernel itself has SocketCAN and vcan (and we may create interfaces), the
# command runs natively after creating vcan0..vcan(N-1). Otherwise it boots user-mode Linux
# (Debian's user-mode-linux: /usr/bin/linux.uml) with the host's filesystem as its root
# (hostfs), loads can, can-raw, can-dev and vcan from /usr/lib/uml/modules/<version>/, creates
# the interfaces, runs the command in the guest (same binaries, same paths, same working
# directory) and halts. UML's own exit status does not carry the command's, so the guest
# writes it to a file that this script reads back.
#
# Exit status: the command's; 77 (CTest SKIP_RETURN_CODE) when neither vcan on the host nor
# linux.uml is available; 1 when the guest did not report a status (crash, timeout).
set -u

vcan=1
timeout_s=120
mem=384M
while [ $# -gt 0 ]; do
    case "$1" in
        --vcan) vcan="$2"; shift 2 ;;
        --timeout) timeout_s="$2"; shift 2 ;;
        --mem) mem="$2"; shift 2 ;;
        --help|-h) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        --) shift; break ;;
        *) echo "run-in-uml.sh: unknown option: $1" >&2; exit 2 ;;
    esac
done
if [ $# -eq 0 ]; then
    echo "run-in-uml.sh: no command given" >&2
    exit 2
fi
case "$vcan" in ''|*[!0-9]*) echo "run-in-uml.sh: bad value for --vcan: $vcan" >&2; exit 2 ;; esac
case "$timeout_s" in ''|*[!0-9]*) echo "run-in-uml.sh: bad value for --timeout: $timeout_s" >&2; exit 2 ;; esac

PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin:$PATH
export PATH

# ---- native: the host kernel has vcan ------------------------------------------------------
probe=swbprobe$$
if ip link add dev "$probe" type vcan 2>/dev/null; then
    ip link del dev "$probe"
    echo "run-in-uml.sh: host kernel has vcan: running natively"
    created=""
    i=0
    while [ "$i" -lt "$vcan" ]; do
        if ! ip link show "vcan$i" >/dev/null 2>&1; then
            ip link add dev "vcan$i" type vcan && created="$created vcan$i"
        fi
        ip link set up "vcan$i"
        i=$((i + 1))
    done
    timeout -k 5 "$timeout_s" "$@"
    rc=$?
    for dev in $created; do ip link del dev "$dev" 2>/dev/null; done
    exit $rc
fi

# ---- user-mode Linux -----------------------------------------------------------------------
uml=$(command -v linux.uml || true)
if [ -z "$uml" ]; then
    echo "SKIP: neither vcan in the host kernel nor user-mode Linux (apt-get install user-mode-linux kmod iproute2 can-utils)"
    exit 77
fi
moddir=$(ls -d /usr/lib/uml/modules/* 2>/dev/null | head -n 1)
if [ -z "$moddir" ] || [ ! -f "$moddir/kernel/drivers/net/can/vcan.ko" ]; then
    echo "SKIP: user-mode Linux has no vcan module under /usr/lib/uml/modules"
    exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/swarmbot-uml.XXXXXX") || exit 1
umid="swb$$"
cleanup() {
    rm -rf "$work"
    rm -rf "${HOME:-/root}/.uml/$umid" 2>/dev/null
}
trap cleanup EXIT INT TERM

# The guest's init: the command is quoted into it word by word.
quoted=""
for arg in "$@"; do
    quoted="$quoted '$(printf '%s' "$arg" | sed "s/'/'\\\\''/g")'"
done
cat > "$work/init.sh" <<GUEST
#!/bin/sh
export PATH='$PATH'
export HOME=/root
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t tmpfs tmpfs /run 2>/dev/null
M=/usr/lib/uml/modules/\$(uname -r)/kernel
ok=1
for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko; do
    insmod "\$M/\$m" || { echo "uml guest: insmod \$m failed"; ok=0; }
done
ip link set up lo
i=0
while [ "\$i" -lt $vcan ]; do
    ip link add dev "vcan\$i" type vcan && ip link set up "vcan\$i" || ok=0
    i=\$((i + 1))
done
if [ "\$ok" = 1 ]; then
    cd '$(pwd)'
    $quoted
    echo \$? > '$work/status'
else
    echo "uml guest: could not set up vcan" 
    echo 1 > '$work/status'
fi
sync
halt -f
GUEST
chmod +x "$work/init.sh"

echo "run-in-uml.sh: booting user-mode Linux ($uml, modules $moddir)"
start=$(date +%s)
timeout -k 5 "$timeout_s" "$uml" umid="$umid" mem="$mem" rootfstype=hostfs rootflags=/ rw quiet \
    init="$work/init.sh" con=null con0=fd:0,fd:1 < /dev/null 2>&1 |
    grep -v -E '^(Checking |Core dump limits|Locating the |Adding [0-9]+ bytes|Failed to initialize ubd|epollctl add err)' 
end=$(date +%s)
if [ ! -s "$work/status" ]; then
    echo "run-in-uml.sh: the UML guest reported no exit status (crashed or timed out after ${timeout_s}s)"
    exit 1
fi
rc=$(cat "$work/status")
echo "run-in-uml.sh: command exited with status $rc (UML run $((end - start)) s)"
exit "$rc"
