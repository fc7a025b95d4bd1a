"""A real small file system to fill up (a tmpfs, mounted as root), for the tests of what
a full disk does to the files that matter."""
import os
import subprocess

import pytest


def mounted(tmp_path, size="4m"):
    """A new tmpfs of ``size`` mounted at ``tmp_path/small`` (the test skips if it cannot be
    mounted); the caller unmounts it."""
    mnt = tmp_path / "small"
    mnt.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(mnt)]).returncode:
        pytest.skip("cannot mount a tmpfs here")
    return mnt


def fill(mnt):
    """Fill the file system to its last block; returns the filler file."""
    filler = mnt / "filler"
    fd = os.open(filler, os.O_WRONLY | os.O_CREAT)
    try:
        while os.write(fd, b"\0" * 4096):
            pass
    except OSError:
        pass
    finally:
        os.close(fd)
    return filler
