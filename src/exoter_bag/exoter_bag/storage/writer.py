"""A rosbag2-style bag: a folder with ``metadata.yaml`` and one ``<folder name>_0.mcap``.

:class:`BagWriter` registers topics (a ``ros2msg`` schema per type, a ``cdr`` channel per
topic carrying the offered QoS profiles and the type hash as rosbag2's MCAP plugin does),
appends serialized messages and, on :meth:`BagWriter.close`, finalizes the MCAP file (with a
``rosbag2`` metadata record holding the serialized metadata, as Jazzy's plugin writes it) and
writes ``metadata.yaml``. ROS-free: the messages arrive already serialized.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError
from exoter_bag.storage.mcap_writer import DEFAULT_CHUNK_SIZE, McapFileWriter
from exoter_bag.storage.metadata import (
    METADATA_FILE,
    BagMetadata,
    TopicInfo,
    dump_yaml,
    write_metadata,
)
from exoter_bag.storage.msgdefs import full_definition


@dataclass
class _Topic:
    info: TopicInfo
    channel_id: int
    sequence: int = 0


def prepare_bag_dir(bag_dir: Path) -> Path:
    """Create ``bag_dir`` (and its parents); BagError if it exists and is not empty."""
    if bag_dir.exists():
        if not bag_dir.is_dir():
            raise BagError(f"bag folder {bag_dir} exists and is not a folder")
        if any(bag_dir.iterdir()):
            raise BagError(f"bag folder {bag_dir} exists and is not empty")
    try:
        bag_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise BagError(f"cannot create bag folder {bag_dir}: {exc.strerror}") from exc
    return bag_dir


class BagWriter:
    """Writes one bag; see the module docstring."""

    def __init__(self, bag_dir: Path, compression: str = "zstd",
                 chunk_size: int = DEFAULT_CHUNK_SIZE, *, file_name: str | None = None) -> None:
        self.bag_dir = prepare_bag_dir(Path(bag_dir))
        self.mcap_name = file_name or f"{self.bag_dir.resolve().name}_0.mcap"
        self.mcap = McapFileWriter(self.bag_dir / self.mcap_name, compression, chunk_size)
        self._schemas: dict[str, int] = {}
        self._topics: dict[str, _Topic] = {}

    @property
    def topics(self) -> list[TopicInfo]:
        return [t.info for t in self._topics.values()]

    @property
    def message_count(self) -> int:
        return self.mcap.message_count

    def has_topic(self, name: str) -> bool:
        return name in self._topics

    def add_topic(self, name: str, type_name: str, offered_qos_profiles: list[dict],
                  type_description_hash: str = "", *, schema: tuple[str, bytes] | None = None
                  ) -> None:
        """Register a topic; ``schema`` = (encoding, data) overrides the local definitions."""
        if name in self._topics:
            raise ValueError(f"topic {name} is already in the bag")
        schema_id = self._schemas.get(type_name)
        if schema_id is None:
            if schema is None:
                encoding, text = full_definition(type_name)
                schema = (encoding, text.encode("utf-8"))
            schema_id = self.mcap.add_schema(type_name, schema[0], schema[1])
            self._schemas[type_name] = schema_id
        channel_id = self.mcap.add_channel(name, "cdr", schema_id, {
            "offered_qos_profiles": qos_mod.dump_profiles(offered_qos_profiles),
            "topic_type_hash": type_description_hash,
        })
        self._topics[name] = _Topic(TopicInfo(name, type_name, 0, "cdr",
                                              list(offered_qos_profiles),
                                              type_description_hash), channel_id)

    def write(self, topic: str, data: bytes, log_time: int, publish_time: int | None = None,
              sequence: int | None = None) -> None:
        """Append one serialized (CDR) message of a registered topic."""
        t = self._topics[topic]
        t.sequence += 1
        t.info.message_count += 1
        self.mcap.add_message(t.channel_id, log_time,
                              log_time if publish_time is None else publish_time, data,
                              t.sequence if sequence is None else sequence)

    def flush(self) -> None:
        """Put the messages so far on disk (as one chunk)."""
        self.mcap.flush_chunk()

    def metadata(self, custom_data: dict[str, str] | None = None) -> BagMetadata:
        start = self.mcap.start_time or 0
        return BagMetadata(
            storage_identifier="mcap", relative_file_paths=[self.mcap_name],
            starting_time_ns=start, duration_ns=max(0, self.mcap.end_time - start),
            message_count=self.mcap.message_count, topics=self.topics,
            custom_data=custom_data or None)

    def close(self, custom_data: dict[str, str] | None = None) -> BagMetadata:
        """Finalize the MCAP file and write metadata.yaml (with rosbag2's free-form
        ``custom_data``); the bag's metadata."""
        meta = self.metadata(custom_data)
        if not self.mcap.closed:
            self.mcap.add_metadata("rosbag2", {"serialized_metadata": dump_yaml(meta.to_dict())})
            self.mcap.close()
        write_metadata(self.bag_dir, meta)
        return meta


__all__ = ["METADATA_FILE", "BagWriter", "prepare_bag_dir"]
