"""What every windpitch test script shares: a fresh work directory, and the
verdict printed the same way (each failure, then the count) as an exit code."""

import os
import shutil


def fresh_directory(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def verdict(failures, where=None):
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failures" + (f"; {where}" if where else ""))
    return 1 if failures else 0
