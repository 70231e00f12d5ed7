"""The numbers behind the add-on's enum items, which is what a .blend stores for a choice.

Blender's menus hand the picked item's number back through a float, exact only below 2**24: a
larger number comes back as a neighbour that matches no item, and the field goes blank. A
value's number is a hash of its name reduced modulo the largest prime below 2**24: below the
limit, and stable whatever other values a binary offers or a later version adds. Version 0.1
used crc32 & 0x7FFFFFFF (`legacy_number`); files it saved are mapped on load
(properties.migrate_legacy_numbers). No `bpy`.
"""
from __future__ import annotations

import zlib

LIMIT = 2 ** 24
MODULUS = 16_777_213   # the largest prime below 2**24


def enum_number(value: str) -> int:
    return zlib.crc32(value.encode()) % MODULUS


def legacy_number(value: str) -> int:
    """The number version 0.1 gave a value (and saved in .blend files)."""
    return zlib.crc32(value.encode()) & 0x7FFFFFFF
