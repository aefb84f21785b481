"""MAVLink 2 message signing: a new key file, and giving the autopilot the same key.

The link signs every frame and refuses every unsigned or wrongly signed one when
``LinkConfig.signing_key_file`` is set (``codec.new_mavlink``; pymavlink checks the signature,
its timestamp and replays). The autopilot must hold the same 32-byte key. MAVLink's way to give
it one is SETUP_SIGNING (message 256: key and initial timestamp), sent to the autopilot over a
trusted link (PX4 versions with signing store it under ``mavlink/`` on the SD card, or the
SITL root, and sign from then on per ``MAV_SIGN_CFG``). docs/hardening_mavlink.md has the steps.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from skypilot.errors import RefusedInputError

from .link import MavLink

SIGNING_EPOCH = 1420070400  # 2015-01-01 UTC: signing timestamps count 10 us from here


def signing_timestamp(now: float | None = None) -> int:
    return int(((time.time() if now is None else now) - SIGNING_EPOCH) * 100000)


def write_new_key(path: str | Path) -> bytes:
    """A fresh random key as 64 hex digits in a new file (mode 600); never overwrites one."""
    key = os.urandom(32)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        raise RefusedInputError(f"{path}: exists; a signing key file is never overwritten") from None
    except OSError as exc:
        raise RefusedInputError(f"{path}: cannot create ({exc.strerror or exc})") from None
    with os.fdopen(fd, "w") as f:
        f.write(key.hex() + "\n")
    return key


def send_setup_signing(link: MavLink, key: bytes, repeats: int = 3) -> None:
    """SETUP_SIGNING with ``key`` to the locked autopilot (no ACK exists: sent a few times)."""
    if len(key) != 32:
        raise RefusedInputError("a MAVLink signing key is 32 bytes")
    for _ in range(repeats):
        link.send(link.mav.setup_signing_encode(link.target_system, link.target_component,
                                                list(key), signing_timestamp()))
        time.sleep(0.1)
