#!/bin/sh
# PID 1 of the user-mode Linux guest (docs/design.md §4.2): the host's root is mounted read-only through hostfs, so the
# guest runs the host's own binaries. Loads the CAN modules, brings up the virtual CAN interfaces, runs the stage
# script named by ILDVS_UML_STAGE (passed on the kernel command line, which becomes init's environment) and
# prints a marker with its exit code: UML's own exit code does not carry it.
PATH=/usr/sbin:/usr/bin:/sbin:/bin
export PATH
mount -t proc proc /proc
mount -t sysfs sysfs /sys
# Scratch space is a tmpfs on /run, exported as TMPDIR. Nothing is mounted over /tmp: a checkout under /tmp (a
# fresh clone in a temporary folder) must stay visible to the guest.
mount -t tmpfs tmpfs /run
mkdir -p /run/tmp
TMPDIR=/run/tmp
export TMPDIR
rc=1
modules=/usr/lib/uml/modules/$(uname -r)/kernel
if busybox insmod "$modules/net/can/can.ko" &&
   busybox insmod "$modules/net/can/can-raw.ko" &&
   busybox insmod "$modules/drivers/net/can/dev/can-dev.ko" &&
   busybox insmod "$modules/drivers/net/can/vcan.ko" &&
   busybox insmod "$modules/net/sched/sch_plug.ko"; then
  # Loopback for DDS (ildvs-controld's participant binds to lo).
  ip link set lo up
  # vcan0: CAN FD capable (MTU 72); vcan1: classic only (MTU 16), for the refusal tests; vcan2: classic behind
  # a plug qdisc that releases nothing and holds 160 bytes, so writes beyond ten frames fail with ENOBUFS (the
  # full transmit queue test).
  ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 && ip link set vcan0 up &&
  ip link add dev vcan1 type vcan && ip link set vcan1 mtu 16 && ip link set vcan1 up &&
  ip link add dev vcan2 type vcan && ip link set vcan2 mtu 16 && ip link set vcan2 up &&
  tc qdisc add dev vcan2 root plug limit 160
  if [ $? -eq 0 ]; then
    /bin/sh "$ILDVS_UML_STAGE" "$ILDVS_UML_OUT"
    rc=$?
  else
    echo "uml_init: cannot create vcan0/vcan1/vcan2 (or the plug qdisc on vcan2)"
  fi
else
  echo "uml_init: cannot load the CAN modules from $modules"
fi
echo "ILDVS-UML-RESULT rc=$rc"
busybox poweroff -f
