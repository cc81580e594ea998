#!/usr/bin/python3
"""Runs a command with no page both writable and executable: prctl(PR_SET_MDWE, PR_MDWE_REFUSE_EXEC_GAIN),
inherited across exec (Linux 6.3 or later). That is what a unit's MemoryDenyWriteExecute=yes refuses (systemd
does it with seccomp), so a process that must JIT code fails here the way it would under the unit.
Exits 77 naming the reason when the kernel cannot do it. Usage: mdwe_exec.py COMMAND [ARG...]"""
import ctypes
import os
import sys

PR_SET_MDWE = 65
PR_MDWE_REFUSE_EXEC_GAIN = 1

if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
    print(__doc__)
    sys.exit(0 if len(sys.argv) >= 2 else 2)
libc = ctypes.CDLL(None, use_errno=True)
if libc.prctl(PR_SET_MDWE, PR_MDWE_REFUSE_EXEC_GAIN, 0, 0, 0) != 0:
    print("mdwe_exec: this kernel has no PR_SET_MDWE (%s)" % os.strerror(ctypes.get_errno()))
    sys.exit(77)
os.execvp(sys.argv[1], sys.argv[1:])
