"""The end of every end-to-end test script: print each failure, exit 1 if any, else print PASS."""
import sys


def finish(failures):
    for f in failures:
        print("FAIL: " + f)
    if failures:
        sys.exit(1)
    print("PASS")
