"""What every windpitch test script shares: a fresh work directory, the
verdict printed the same way (each failure, then the count) as an exit code,
and the one way to skip (a reason, and ctest's SKIP_RETURN_CODE)."""

import os
import shutil

SKIP = 77  # ctest's SKIP_RETURN_CODE for the script tests that may skip


def fresh_directory(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def verdict(failures, where=None):
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failures" + (f"; {where}" if where else ""))
    return 1 if failures else 0


def skip(reason):
    """Only for what this machine cannot run at all (not root, say); the reason
    is printed on a line scripts/test's summary finds."""
    print("SKIPPED:", reason)
    return SKIP
