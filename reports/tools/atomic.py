"""Writing a report file atomically: a temporary file beside it, then a rename, so that a
reader never sees half a file and a failed run leaves the old one."""
import os


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
