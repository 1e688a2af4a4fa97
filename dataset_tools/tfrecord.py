"""TFRecord files and the `tf.train.Example` messages they hold, read (and, for tests, written) without TensorFlow.

A TFRecord file is a sequence of records, each `length` (uint64, little-endian), the masked CRC-32C of those 8 bytes
(uint32), `length` bytes of data and the masked CRC-32C of the data. Both checksums are verified (google-crc32c, a C
extension), so a truncated or corrupted shard is refused with the record's offset instead of parsed into garbage.

The data of an RLDS shard is a serialized `tf.train.Example`: a map from feature name to a list of bytes, float32 or
int64 values. Its five message types are declared here through protobuf's descriptor API (the same wire format as
TensorFlow's `example.proto`, parsed by protobuf's own C parser); `parse_example` turns one into
{name: list[bytes] | float32 array | int64 array}.
"""

import struct
from collections.abc import Iterator
from pathlib import Path

import google_crc32c
import numpy as np
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

from dataset_tools.errors import SourceError

_HEADER = struct.Struct("<QI")  # length, masked CRC of the length
_FOOTER = struct.Struct("<I")  # masked CRC of the data
_MASK_DELTA = 0xA282EAD8

Value = list[bytes] | np.ndarray


def masked_crc(data: bytes) -> int:
    """TFRecord's masked CRC-32C of `data`: the CRC rotated right by 15 bits plus a constant, modulo 2**32."""
    crc = google_crc32c.value(data)
    return (((crc >> 15) | (crc << 17)) + _MASK_DELTA) & 0xFFFFFFFF


def record_offsets(path: Path) -> list[int]:
    """The byte offset of every record of a TFRecord file, from the length headers (data is skipped, not read).

    Raises:
        SourceError: a header whose checksum fails or a record that runs past the end of the file.
    """
    offsets, size = [], path.stat().st_size
    with path.open("rb") as handle:
        offset = 0
        while offset < size:
            length = _read_header(handle, path, offset)
            end = offset + _HEADER.size + length + _FOOTER.size
            if end > size:
                raise SourceError(path, f"record at byte {offset} needs {end} bytes but the file has {size} "
                                        "(truncated)")
            offsets.append(offset)
            handle.seek(end)
            offset = end
    return offsets


def read_record(path: Path, offset: int) -> bytes:
    """The data of the record at byte `offset`, both checksums verified.

    Raises:
        SourceError: a checksum that fails, or a truncated record.
    """
    with path.open("rb") as handle:
        handle.seek(offset)
        length = _read_header(handle, path, offset)
        data = handle.read(length)
        footer = handle.read(_FOOTER.size)
    if len(data) != length or len(footer) != _FOOTER.size:
        raise SourceError(path, f"record at byte {offset} is truncated")
    if _FOOTER.unpack(footer)[0] != masked_crc(data):
        raise SourceError(path, f"record at byte {offset}: its data fails its CRC-32C (corrupted)")
    return data


def iter_records(path: Path) -> Iterator[bytes]:
    """Every record's data, in order (see `read_record`)."""
    for offset in record_offsets(path):
        yield read_record(path, offset)


def write_records(path: Path, records: list[bytes]) -> None:
    """Write `records` as a TFRecord file (what TensorFlow's `TFRecordWriter` writes)."""
    with path.open("wb") as handle:
        for data in records:
            length = struct.pack("<Q", len(data))
            handle.write(length + struct.pack("<I", masked_crc(length)) + data + _FOOTER.pack(masked_crc(data)))


def _read_header(handle, path: Path, offset: int) -> int:
    header = handle.read(_HEADER.size)
    if len(header) != _HEADER.size:
        raise SourceError(path, f"record at byte {offset} is truncated")
    length, crc = _HEADER.unpack(header)
    if crc != masked_crc(header[:8]):
        raise SourceError(path, f"record at byte {offset}: its length fails its CRC-32C (not a TFRecord file, or "
                                "corrupted)")
    return length


# ---------------------------------------------------------------------------------------------------- tf.train.Example
def _example_message_class() -> type:
    """The `tf.train.Example` message class, declared from its five message types."""
    field = descriptor_pb2.FieldDescriptorProto
    file = descriptor_pb2.FileDescriptorProto(name="videoglue_example.proto", package="videoglue_tf", syntax="proto3")
    for name, kind in (("BytesList", field.TYPE_BYTES), ("FloatList", field.TYPE_FLOAT),
                       ("Int64List", field.TYPE_INT64)):
        file.message_type.add(name=name).field.add(name="value", number=1, type=kind, label=field.LABEL_REPEATED)
    feature = file.message_type.add(name="Feature")
    feature.oneof_decl.add(name="kind")
    for number, name in enumerate(("bytes_list", "float_list", "int64_list"), start=1):
        list_type = ".videoglue_tf." + name.title().replace("_", "")
        feature.field.add(name=name, number=number, type=field.TYPE_MESSAGE, label=field.LABEL_OPTIONAL,
                          type_name=list_type, oneof_index=0)
    features = file.message_type.add(name="Features")
    features.field.add(name="feature", number=1, type=field.TYPE_MESSAGE, label=field.LABEL_REPEATED,
                       type_name=".videoglue_tf.Features.FeatureEntry")
    entry = features.nested_type.add(name="FeatureEntry")
    entry.options.map_entry = True
    entry.field.add(name="key", number=1, type=field.TYPE_STRING, label=field.LABEL_OPTIONAL)
    entry.field.add(name="value", number=2, type=field.TYPE_MESSAGE, label=field.LABEL_OPTIONAL,
                    type_name=".videoglue_tf.Feature")
    file.message_type.add(name="Example").field.add(name="features", number=1, type=field.TYPE_MESSAGE,
                                                    label=field.LABEL_OPTIONAL, type_name=".videoglue_tf.Features")
    pool = descriptor_pool.DescriptorPool()
    pool.Add(file)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName("videoglue_tf.Example"))


Example = _example_message_class()


def parse_example(data: bytes, path: Path) -> dict[str, Value]:
    """{feature name: list of bytes | float32 array | int64 array} of a serialized `tf.train.Example`.

    Raises:
        SourceError: `data` is not an Example.
    """
    example = Example()
    try:
        example.ParseFromString(data)
    except Exception as exc:  # protobuf's DecodeError, and the C parser's RuntimeError
        raise SourceError(path, f"a record is not a tf.train.Example ({exc})") from exc
    out: dict[str, Value] = {}
    for name, feature in example.features.feature.items():
        kind = feature.WhichOneof("kind")
        if kind == "bytes_list":
            out[name] = list(feature.bytes_list.value)
        elif kind == "float_list":
            out[name] = np.asarray(feature.float_list.value, dtype=np.float32)
        elif kind == "int64_list":
            out[name] = np.asarray(feature.int64_list.value, dtype=np.int64)
        else:
            out[name] = []
    return out


def serialize_example(features: dict[str, Value]) -> bytes:
    """A serialized `tf.train.Example` of {name: list of bytes | float array | int array} (tests' fakes)."""
    example = Example()
    for name, value in features.items():
        feature = example.features.feature[name]
        if isinstance(value, list):
            feature.bytes_list.value.extend(value)
        elif np.issubdtype(np.asarray(value).dtype, np.floating):
            feature.float_list.value.extend(np.asarray(value, np.float32).ravel().tolist())
        else:
            feature.int64_list.value.extend(np.asarray(value, np.int64).ravel().tolist())
    return example.SerializeToString()
