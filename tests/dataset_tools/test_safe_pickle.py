"""Released pickles are read without running code: the restricted unpickler gives plain pickle's objects for every
data pickle (Python 2 and 3, every protocol, NumPy arrays, dtypes and scalars), turns ROS messages into inert
stand-ins, and refuses any other global before calling it; in every layout a malicious pickle runs nothing and is
named, and `--allow-pickle` is the only way to unpickle it."""

import collections
import contextlib
import datetime
import io
import os
import pickle
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from convert_fakes import avdc_metaworld_tree, bridge_numpy_file, bridge_trajectory, calvin_split
from convert_readback import read_back
from py2_pickle import py2_pickle

from dataset_tools.convert_episodes import convert_episodes
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts import LayoutOptions
from dataset_tools.options import OutputOptions
from dataset_tools.safe_pickle import InertMessage, UnsafePickle, load_npy, load_pickle, unpickle

NEW = "2022-01-05_12-00-00"


def _ran(marker: str) -> str:
    """What a malicious pickle calls: leaves `marker` behind (a test would see that code ran)."""
    Path(marker).write_text("ran")
    return "payload"


class Payload:
    """Unpickles by calling `_ran(marker)`: the shape of every code-running pickle (`__reduce__` -> a callable)."""

    def __init__(self, marker: Path) -> None:
        self.marker = str(marker)

    def __reduce__(self) -> tuple:
        return _ran, (self.marker,)


class SystemCall:
    """Unpickles by calling os.system (never loaded unrestricted here)."""

    def __reduce__(self) -> tuple:
        return os.system, ("true",)


def _data() -> dict:
    return {"state": np.arange(12.0).reshape(3, 4), "image": np.zeros((2, 4, 4, 3), np.uint8),
            "mask": np.array([True, False]), "fortran": np.asfortranarray(np.arange(6.0).reshape(2, 3)),
            "record": np.array([(1, 2.5)], dtype=[("a", "<i4"), ("b", "<f8")]), "words": np.array(["ab", "c"]),
            "objects": np.array([{"k": 1}, None], dtype=object), "dtype": np.dtype("float32"),
            "scalars": [np.float32(1.5), np.int64(-3), np.bool_(True)], "text": "put the spoon in the pot",
            "raw": b"\x00\xff", "numbers": (1, 2.5, 3 + 4j, None, True), "set": {1, 2}, "frozen": frozenset("ab"),
            "ordered": collections.OrderedDict(a=1), "when": datetime.datetime(2021, 7, 23, 10, 0),
            "span": datetime.timedelta(seconds=0.2), "nested": [[1, [2]], {"x": ()}], "big": 2**70}


def _equal(a: object, b: object) -> bool:
    if isinstance(a, np.ndarray):
        return (isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape
                and a.flags.f_contiguous == b.flags.f_contiguous
                and all(_equal(x, y) for x, y in zip(a.ravel().tolist(), b.ravel().tolist(), strict=True)))
    if isinstance(a, dict):
        return type(a) is type(b) and a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b, strict=True))
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_every_data_pickle_loads_as_plain_pickle_loads_it(protocol: int) -> None:
    data = pickle.dumps(_data(), protocol=protocol)
    expected = pickle.loads(data, encoding="latin1")
    assert _equal(unpickle(io.BytesIO(data)), expected)
    assert _equal(expected, _data())  # the reference itself is right


def test_numpy_1_module_names_and_python_2_pickles_load() -> None:
    data = pickle.dumps({"a": np.arange(3.0), "s": np.float64(2.0)}, protocol=2).replace(b"numpy._core", b"numpy.core")
    assert b"numpy.core.multiarray" in data and b"numpy._core" not in data  # as NumPy 1 wrote them
    loaded = unpickle(io.BytesIO(data))
    assert _equal(loaded["a"], np.arange(3.0)) and _equal(loaded["s"], np.float64(2.0))
    released = {"full_state": np.arange(14.0).reshape(2, 7), "time_stamp": [1.6e9, 1.6e9 + 0.2], "policy": "VR"}
    assert _equal(unpickle(io.BytesIO(py2_pickle(released))), pickle.loads(py2_pickle(released), encoding="latin1"))
    assert unpickle(io.BytesIO(b"c__builtin__\nset\n((lp0\nI1\naI2\natp1\nRp2\n.")) == {1, 2}  # protocol 0, Python 2


@pytest.mark.parametrize("protocol", [0, 2, 5])
def test_ros_messages_become_inert_stand_ins(monkeypatch: pytest.MonkeyPatch, protocol: int) -> None:
    module = types.ModuleType("sensor_msgs.msg._Image")

    class Image:  # genpy's shape: __slots__, the fields as a list of slot values
        __slots__ = ("data", "height")

        def __init__(self) -> None:
            self.height, self.data = 4, b"\x01\x02"

        def __getstate__(self) -> list:
            return [self.height, self.data]

        def __setstate__(self, state: list) -> None:
            self.height, self.data = state

    Image.__module__, Image.__qualname__ = module.__name__, "Image"
    module.Image = Image
    packages = {"sensor_msgs": types.ModuleType("sensor_msgs"), "sensor_msgs.msg": types.ModuleType("sensor_msgs.msg"),
                module.__name__: module}
    for name, package in packages.items():
        monkeypatch.setitem(sys.modules, name, package)
    data = pickle.dumps({"image": Image()}, protocol=protocol)
    for name in packages:
        monkeypatch.delitem(sys.modules, name)  # the reader has no ROS installed
    image = unpickle(io.BytesIO(data))["image"]
    assert isinstance(image, InertMessage) and image.ros_type == "sensor_msgs.msg._Image.Image"
    assert image.state == [4, b"\x01\x02"]
    assert isinstance(unpickle(io.BytesIO(b"cgenpy.message\nMessage\n(tR.")), InertMessage)  # Bridge's agent_data


@pytest.mark.parametrize("protocol", [0, 2, 4, 5])
def test_a_code_running_pickle_is_refused_before_anything_is_called(tmp_path: Path, protocol: int) -> None:
    marker = tmp_path / "marker"
    for payload, named in ((Payload(marker), "_ran"), (SystemCall(), "system")):
        with pytest.raises(UnsafePickle, match=f"needs .*{named} to unpickle"):
            unpickle(io.BytesIO(pickle.dumps({"state": [payload]}, protocol=protocol)))
    for module, name in (("builtins", "eval"), ("builtins", "getattr"), ("__builtin__", "eval"), ("os", "system"),
                         ("subprocess", "Popen"), ("numpy", "load"), ("copyreg", "_reconstructor")):
        if name == "_reconstructor":  # allowed, but only for stand-ins: a real class is refused when called
            data = f"c{module}\n{name}\n(cbuiltins\nlist\ncbuiltins\nobject\nNtR.".encode()
            with pytest.raises(pickle.UnpicklingError, match="only ROS message stand-ins"):
                unpickle(io.BytesIO(data))
            continue
        with pytest.raises(UnsafePickle):
            unpickle(io.BytesIO(f"c{module}\n{name}\n(S'1'\ntR.".encode()))
    assert not marker.exists()
    assert unpickle(io.BytesIO(pickle.dumps(Payload(marker))), allow_pickle=True) == "payload" and marker.exists()


def test_bytes_decode_only_through_the_latin1_codec() -> None:
    assert unpickle(io.BytesIO(pickle.dumps(b"\x00\xff", protocol=2))) == b"\x00\xff"
    with pytest.raises(pickle.UnpicklingError, match="only latin-1"):
        unpickle(io.BytesIO(b"c_codecs\nencode\n(Vabc\nVrot13\ntR."))


def test_file_readers_name_the_file_and_the_flag(tmp_path: Path) -> None:
    path = tmp_path / "policy_out.pkl"
    path.write_bytes(pickle.dumps([SystemCall()]))
    with pytest.raises(SourceError, match=r"policy_out.pkl: it needs posix.system to unpickle, which could run code;"
                                          r" .*--allow-pickle only if you trust"):
        load_pickle(path)
    path.write_bytes(pickle.dumps([1, 2])[:-3])
    with pytest.raises(SourceError, match="policy_out.pkl: cannot read it"):
        load_pickle(path)
    array = tmp_path / "out.npy"
    np.save(array, np.array([{"a": np.ones(2)}], dtype=object), allow_pickle=True)
    assert _equal(load_npy(array), np.load(array, allow_pickle=True))
    np.save(array, np.arange(6.0).reshape(2, 3))
    assert _equal(load_npy(array), np.arange(6.0).reshape(2, 3))
    np.save(array, np.array([SystemCall()], dtype=object), allow_pickle=True)
    with pytest.raises(SourceError, match="out.npy: it needs posix.system"):
        load_npy(array)


# -- every layout that reads pickles: a malicious one runs nothing and is named -------------------------------
def _out(root: Path, **options) -> OutputOptions:
    return OutputOptions(root, "local/test", **options)


def _layouts(tmp_path: Path, marker: Path) -> list[tuple[str, Path, Path]]:
    """(layout, input folder, the pickle in it replaced by a malicious one) for each layout that reads pickles."""
    bridge = bridge_trajectory(tmp_path / "bridge", NEW, 0, 0, 5)
    (bridge / "obs_dict.pkl").write_bytes(pickle.dumps({"full_state": Payload(marker)}))
    bridge_actions = bridge_trajectory(tmp_path / "bridge_actions", NEW, 0, 0, 5)
    (bridge_actions / "policy_out.pkl").write_bytes(pickle.dumps([{"actions": Payload(marker)}] * 4))
    avdc = avdc_metaworld_tree(tmp_path / "avdc", {"door-open": {"corner": [4]}})
    (avdc / "door-open" / "corner" / "000" / "action.pkl").write_bytes(pickle.dumps([[Payload(marker)] * 3]))
    numpy_file = bridge_numpy_file(tmp_path / "numpy" / "put_banana" / "val" / "out.npy", [3])
    np.save(numpy_file, np.array([Payload(marker)], dtype=object), allow_pickle=True)
    calvin = calvin_split(tmp_path / "calvin", 6, [(1000, 1003, "open the drawer")], sequences=[(1000, 1005)])
    annotations = calvin / "lang_annotations" / "auto_lang_ann.npy"
    np.save(annotations, {"language": {"ann": [Payload(marker)]}, "info": {"indx": [(1000, 1003)]}},
            allow_pickle=True)
    return [("bridge", tmp_path / "bridge", bridge / "obs_dict.pkl"),
            ("bridge", tmp_path / "bridge_actions", bridge_actions / "policy_out.pkl"),
            ("avdc", tmp_path / "avdc", avdc / "door-open" / "corner" / "000" / "action.pkl"),
            ("bridge-numpy", tmp_path / "numpy", numpy_file), ("calvin", tmp_path / "calvin", annotations)]


def test_a_malicious_pickle_runs_nothing_in_any_layout_and_is_named(tmp_path: Path) -> None:
    marker = tmp_path / "marker"
    for layout, folder, pickled in _layouts(tmp_path, marker):
        target = tmp_path / f"out_{folder.name}"
        with pytest.raises(ConversionError, match=f"{pickled}: it needs .*_ran to unpickle.*--allow-pickle"):
            convert_episodes(layout, folder, _out(target))
        assert not marker.exists(), f"{layout}: code ran while reading {pickled}"
        assert not target.exists()
        with contextlib.suppress(ConversionError, SourceError):  # trusted: plain pickle runs it (the data may be bad)
            convert_episodes(layout, folder, _out(target), options=LayoutOptions(allow_pickle=True))
        assert marker.exists(), f"{layout}: --allow-pickle did not unpickle {pickled}"
        marker.unlink()


def test_python_2_bridge_pickles_convert_as_python_3_ones(tmp_path: Path) -> None:
    bridge_trajectory(tmp_path / "py3", NEW, 0, 0, 5, seed=2)
    bridge_trajectory(tmp_path / "py2", NEW, 0, 0, 5, seed=2, python2=True)
    convert_episodes("bridge", tmp_path / "py3", _out(tmp_path / "out3"))
    convert_episodes("bridge", tmp_path / "py2", _out(tmp_path / "out2"))
    (_, (three,)), (_, (two,)) = read_back(tmp_path / "out3"), read_back(tmp_path / "out2")
    assert two.arrays["action"][:, 0].tolist() == [200, 201, 202, 0]
    for key in ("action", "observation.state"):
        assert np.array_equal(two.arrays[key], three.arrays[key])
