"""Pickles as Python 2's cPickle (protocol 2) writes them, the shape of BridgeData's released `obs_dict.pkl` and
`policy_out.pkl`: str as (SHORT_)BINSTRING, NumPy 1 module names (`numpy.core.multiarray`), arrays as
`_reconstruct(ndarray, (0,), 'b')` + BUILD `(1, shape, dtype, is_fortran, raw bytes)`, dtypes as
`dtype('f8', 0, 1)` + BUILD `(3, '<', None, None, None, -1, -1, 0)`. Only what those files hold: dict, list, str,
int, float, bool, None and C-contiguous numeric arrays."""

import struct
from typing import Any

import numpy as np


def _string(data: bytes) -> bytes:
    if len(data) < 256:
        return b"U" + bytes([len(data)]) + data  # SHORT_BINSTRING
    return b"T" + struct.pack("<i", len(data)) + data  # BINSTRING


def _int(value: int) -> bytes:
    if 0 <= value < 256:
        return b"K" + bytes([value])
    return b"J" + struct.pack("<i", value)


def _dtype(dtype: np.dtype) -> bytes:
    order = b"|" if dtype.itemsize == 1 else b"<"
    return (b"cnumpy\ndtype\n" + _string(dtype.str[1:].encode()) + _int(0) + _int(1) + b"\x87R"
            + b"(" + _int(3) + _string(order) + b"NNN" + _int(-1) + _int(-1) + _int(0) + b"tb")


def _dump(value: Any) -> bytes:
    if value is None:
        return b"N"
    if isinstance(value, bool):
        return b"\x88" if value else b"\x89"
    if isinstance(value, int):
        return _int(value)
    if isinstance(value, float):
        return b"G" + struct.pack(">d", value)
    if isinstance(value, str):
        return _string(value.encode("latin1"))
    if isinstance(value, list):
        return b"]" + (b"(" + b"".join(map(_dump, value)) + b"e" if value else b"")
    if isinstance(value, dict):
        return b"}" + (b"(" + b"".join(_dump(k) + _dump(v) for k, v in value.items()) + b"u" if value else b"")
    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
        array = np.ascontiguousarray(value).astype(value.dtype.newbyteorder("<"))
        shape = b"(" + b"".join(_int(n) for n in array.shape) + b"t"
        return (b"cnumpy.core.multiarray\n_reconstruct\ncnumpy\nndarray\n" + _int(0) + b"\x85" + _string(b"b")
                + b"\x87R" + b"(" + _int(1) + shape + _dtype(array.dtype) + b"\x89" + _string(array.tobytes())
                + b"tb")
    raise TypeError(f"no Python 2 form for {type(value).__name__} here")


def py2_pickle(value: Any) -> bytes:
    """`value` pickled as Python 2.7's cPickle.dump(value, f, 2) pickles it (without the memo)."""
    return b"\x80\x02" + _dump(value) + b"."
