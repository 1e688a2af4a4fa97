"""Reading released pickles without running code stored in them.

Every layout reads its pickles (`obs_dict.pkl`, `policy_out.pkl`, AVDC's `action.pkl`, CALVIN's
`auto_lang_ann.npy`, Bridge's `out.npy`) through `load_pickle` / `load_npy`, which unpickle with an allowlist:
builtin containers and scalars, NumPy arrays, dtypes and scalars (NumPy 1 and 2 module names, Python 2 pickles
included), `datetime` values and `collections.OrderedDict`. ROS message classes (`<pkg>_msgs.msg._<Type>`, the
`genpy`/`rospy` time types), as in Bridge's `agent_data.pkl`, become inert stand-ins that only hold their fields.
Any other global a pickle names (`os.system`, `builtins.eval`, a user class) is refused with `UnsafePickle`
before anything is called; `allow_pickle=True` (`--allow-pickle`) falls back to plain unpickling for trusted files
that need such classes.
"""

import _compat_pickle
import codecs
import collections
import datetime
import pickle
import re
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from dataset_tools.errors import SourceError, reading

_NUMPY_CORE = getattr(np, "_core", None) or np.core
_ROS_MESSAGE_MODULE = re.compile(r"[A-Za-z_]\w*_msgs\.msg(\._\w+)?")
_ROS_TIME_MODULES = ("genpy.rostime", "rospy.rostime", "genpy.message")


class UnsafePickle(pickle.UnpicklingError):
    """A pickle names a global outside the allowlist (`module`.`name`)."""

    def __init__(self, module: str, name: str) -> None:
        super().__init__(f"it needs {module}.{name} to unpickle, which could run code")
        self.module, self.name = module, name


class InertMessage:
    """Stand-in for a ROS message class: holds the pickled fields and runs nothing. `ros_type` is the original
    `module.name`; the fields are attributes (a dict state) or `state` (genpy's list of slot values)."""

    ros_type = ""

    def __init__(self, *args: Any) -> None:
        self.args = args

    def __setstate__(self, state: Any) -> None:
        if isinstance(state, tuple) and len(state) == 2 and (state[0] is None or isinstance(state[0], dict)):
            state = {**(state[0] or {}), **(state[1] or {})}  # (dict, slots) state of a __slots__ class
        if isinstance(state, dict):
            self.__dict__.update(state)
        else:
            self.state = state

    def __repr__(self) -> str:
        return f"InertMessage({self.ros_type})"


def _inert_class(module: str, name: str) -> type[InertMessage]:
    return type(name, (InertMessage,), {"ros_type": f"{module}.{name}", "__module__": __name__})


def _reconstructor(cls: type, base: type, state: Any) -> Any:
    """Protocol 0/1's `copyreg._reconstructor`, for stand-ins only (whose construction runs nothing)."""
    if not (isinstance(cls, type) and issubclass(cls, InertMessage)) or base is not object or state is not None:
        raise pickle.UnpicklingError(f"copyreg._reconstructor of {cls!r} from {base!r}: only ROS message stand-ins")
    return object.__new__(cls)


def _encode(text: str, encoding: str = "latin1") -> bytes:
    """Protocol 0-2's `_codecs.encode`, which Python 3 uses to pickle bytes: only the latin-1 codec."""
    if codecs.lookup(encoding).name != "iso8859-1":
        raise pickle.UnpicklingError(f"_codecs.encode with codec {encoding!r}: only latin-1")
    return codecs.encode(text, "latin1")


_BUILTINS = (object, bool, int, float, complex, str, bytes, bytearray, list, tuple, dict, set, frozenset, slice, range)
_ALLOWED: dict[tuple[str, str], Any] = {
    **{("builtins", t.__name__): t for t in _BUILTINS},
    ("collections", "OrderedDict"): collections.OrderedDict,
    **{("datetime", t.__name__): t for t in (datetime.datetime, datetime.date, datetime.time, datetime.timedelta,
                                             datetime.timezone)},
    ("numpy", "ndarray"): np.ndarray,
    ("numpy", "dtype"): np.dtype,
    **{(f"numpy.{core}.multiarray", "_reconstruct"): _NUMPY_CORE.multiarray._reconstruct for core in ("core", "_core")},
    **{(f"numpy.{core}.multiarray", "scalar"): _NUMPY_CORE.multiarray.scalar for core in ("core", "_core")},
    **{(f"numpy.{core}.numeric", "_frombuffer"): _NUMPY_CORE.numeric._frombuffer for core in ("core", "_core")},
    ("copyreg", "_reconstructor"): _reconstructor,
    ("_codecs", "encode"): _encode,
}


class RestrictedUnpickler(pickle.Unpickler):
    """An unpickler that resolves only allowlisted globals and ROS stand-ins; anything else raises `UnsafePickle`."""

    def find_class(self, module: str, name: str) -> Any:
        # Python 2 names (__builtin__.set, copy_reg._reconstructor) as pickle's own find_class maps them; the mapped
        # name still has to be on the allowlist.
        module, name = _compat_pickle.NAME_MAPPING.get((module, name), (module, name))
        module = _compat_pickle.IMPORT_MAPPING.get(module, module)
        if (module, name) in _ALLOWED:
            return _ALLOWED[(module, name)]
        if _ROS_MESSAGE_MODULE.fullmatch(module) or module in _ROS_TIME_MODULES:
            return _inert_class(module, name)
        raise UnsafePickle(module, name)


def unpickle(file: BinaryIO, *, allow_pickle: bool = False) -> Any:
    """One pickle from `file`, restricted unless `allow_pickle`. Python 2 pickles decode their str as latin-1 (what
    NumPy's arrays in them need).

    Raises:
        UnsafePickle: (restricted) the pickle names a global outside the allowlist; nothing was called.
    """
    if allow_pickle:
        return pickle.load(file, encoding="latin1")
    return RestrictedUnpickler(file, encoding="latin1").load()


def _refusal(path: Path, exc: UnsafePickle) -> SourceError:
    return SourceError(path, f"{exc}; it is not a plain data pickle. Pass --allow-pickle only if you trust where "
                             f"the file came from (unpickling it then runs any code stored in it)")


def load_pickle(path: Path, *, allow_pickle: bool = False) -> Any:
    """The object pickled in the file at `path` (see `unpickle`).

    Raises:
        SourceError: naming `path`: unreadable, truncated, not a pickle, or (restricted) naming a global outside the
            allowlist (the message says which and about `--allow-pickle`).
    """
    try:
        with reading(path), path.open("rb") as file:
            return unpickle(file, allow_pickle=allow_pickle)
    except SourceError as exc:
        if isinstance(exc.__cause__, UnsafePickle):
            raise _refusal(path, exc.__cause__) from exc.__cause__
        raise


def npy_header(file: BinaryIO, path: Path) -> tuple[tuple[int, ...], bool, np.dtype]:
    """(shape, fortran_order, dtype) of the `.npy` file open at its start; leaves `file` at the array's data.

    Raises:
        SourceError: not a `.npy` file, or a format version other than 1.0 and 2.0.
    """
    with reading(path):
        version = np.lib.format.read_magic(file)
        if version == (1, 0):
            return np.lib.format.read_array_header_1_0(file)
        if version == (2, 0):
            return np.lib.format.read_array_header_2_0(file)
    raise SourceError(path, f".npy format version {version} is not supported (1.0 or 2.0)")


def load_npy(path: Path, *, allow_pickle: bool = False) -> np.ndarray:
    """The array in the `.npy` file at `path`. Numeric arrays are read as `np.load(path)` reads them; object
    arrays (pickled after the header) through the restricted unpickler unless `allow_pickle`.

    Raises:
        SourceError: naming `path`: unreadable, truncated, not a `.npy`, or a pickle naming a global outside the
            allowlist.
    """
    try:
        with reading(path), path.open("rb") as file:
            shape, _, dtype = npy_header(file, path)
            if not dtype.hasobject:
                file.seek(0)
                return np.load(file, allow_pickle=False)
            array = unpickle(file, allow_pickle=allow_pickle)
    except SourceError as exc:
        if isinstance(exc.__cause__, UnsafePickle):
            raise _refusal(path, exc.__cause__) from exc.__cause__
        raise
    if not isinstance(array, np.ndarray) or array.shape != shape or array.dtype != dtype:
        raise SourceError(path, f"its pickled data is {type(array).__name__}, not the header's {dtype} array of "
                                f"shape {shape}")
    return array
