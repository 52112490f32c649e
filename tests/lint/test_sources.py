"""The lines of tests/'s own sources, for the lint tests."""

import os

SKIPPED_DIRS = ("node_modules", "corpus")


def source_lines(root, suffixes, skip_name):
    """(path relative to root, line number, line) of every file under root
    whose name ends with one of suffixes, but skip_name (the lint itself)."""
    for folder, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIPPED_DIRS]
        for name in names:
            if not name.endswith(suffixes) or name == skip_name:
                continue
            path = os.path.join(folder, name)
            for number, line in enumerate(open(path, errors="replace"), 1):
                yield os.path.relpath(path, root), number, line
