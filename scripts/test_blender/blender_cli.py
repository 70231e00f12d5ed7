"""Blender from the command line inside the Debian root (trixie's Blender 4.3.2 or sid's 5.2.2),
optionally with Debian Python packages taken away: an overlay on /usr/lib/python3/dist-packages whose whiteouts delete the package's
files there, in a mount namespace of Blender's own. For that Blender the package is not
installed (its modules are gone from the file system); the root itself is left as it was.
"""
from __future__ import annotations

import os
import stat
import subprocess
import tempfile
from pathlib import Path
from typing import Sequence

DIST_PACKAGES = Path("/usr/lib/python3/dist-packages")
HOME = Path(os.environ.get("HOME", "/tmp/home"))


def _version() -> tuple[int, int]:
    """The root's Blender, (major, minor): its configuration folder is named after it."""
    first = subprocess.run(["blender", "--version"], capture_output=True, text=True,
                           check=True).stdout.split("\n")[0]   # "Blender 5.2.2 LTS"
    major, minor = first.split()[1].split(".")[:2]
    return int(major), int(minor)


VERSION = _version()
CONFIG = f"{VERSION[0]}.{VERSION[1]}"   # ~/.config/blender/<this>/
EXTENSION = HOME / ".config" / "blender" / CONFIG / "extensions" / "user_default" / "light_tree_ab"


def package_entries(package: str) -> list[str]:
    """The names a Debian package puts directly into dist-packages (module, .dist-info, …)."""
    files = subprocess.run(["dpkg", "-L", package], capture_output=True, text=True,
                           check=True).stdout.splitlines()
    return sorted({Path(f).name for f in files if Path(f).parent == DIST_PACKAGES})


def blender(args: Sequence[str], hide: Sequence[str] = (), timeout: float = 600,
            home: Path | None = None) -> subprocess.CompletedProcess:
    """Run `blender ARGS` without the Debian packages `hide`, in HOME `home` (default: the
    one the extension is installed in)."""
    cmd = ["blender", *args]
    env = {**os.environ, "HOME": str(home)} if home else None
    if not hide:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    with tempfile.TemporaryDirectory(prefix="ltab-hide-") as tmp:
        upper, work = Path(tmp) / "upper", Path(tmp) / "work"
        upper.mkdir()
        work.mkdir()
        for package in hide:
            entries = package_entries(package)
            assert entries, f"{package} has nothing in {DIST_PACKAGES}"
            for name in entries:
                os.mknod(upper / name, stat.S_IFCHR | 0o600, os.makedev(0, 0))   # a whiteout
        mount = (f"mount -t overlay overlay -o lowerdir={DIST_PACKAGES},upperdir={upper},"
                 f"workdir={work} {DIST_PACKAGES}")
        # --propagation unchanged: inside a chroot "/" is no mount point to make private, and
        # the root's namespace (in_trixie.sh) is private already.
        return subprocess.run(["unshare", "-m", "--propagation", "unchanged", "/bin/sh", "-c",
                               f'{mount} && exec "$@"', "sh", *cmd],
                              capture_output=True, text=True, timeout=timeout, env=env)


def install_extension(zip_path: Path) -> subprocess.CompletedProcess:
    """Install the zip the way a user does from a shell: Blender's own command."""
    return blender(["--command", "extension", "install-file", "-r", "user_default", "-e",
                    str(zip_path)])
