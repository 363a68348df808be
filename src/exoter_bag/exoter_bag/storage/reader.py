"""Opening a bag for reading (``exoter info``, ``exoter replay``), with one-line errors.

:func:`open_bag` accepts the bag folder (or its ``.mcap`` file), reads ``metadata.yaml`` and
checks that the MCAP file is complete (magic, footer, summary). :meth:`Bag.messages` yields
the serialized messages in log-time order. Anything missing, truncated or damaged raises
:class:`BagError` naming the file and the problem.
"""

from __future__ import annotations

import io
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO, NamedTuple

from mcap.reader import SeekingReader
from mcap.summary import Summary

from exoter_bag.storage.errors import BagError
from exoter_bag.storage.mcap_writer import MAGIC
from exoter_bag.storage.metadata import METADATA_FILE, BagMetadata, read_metadata

# Bags recorded before the sensor models (issue 12) hold the simulation's ground-truth pose on
# <ns>/odom (now <ns>/ground_truth/odom) and its exact currents on <ns>/motor_currents (now
# <ns>/ground_truth/motor_currents; <ns>/motor_currents is the sensed current since).
LEGACY_GROUND_TRUTH = {"ground_truth/odom": "odom", "ground_truth/motor_currents": "motor_currents"}


def _split(name: str) -> tuple[str, str]:
    """(namespace prefix, the rest) of a topic with a ground-truth name (or a legacy one)."""
    for new, old in LEGACY_GROUND_TRUTH.items():
        for tail in (new, old):
            if name == "/" + tail or name.endswith("/" + tail):
                return name[: len(name) - len(tail)], tail
    return "", ""


def legacy_ground_truth_note(topic_names: Iterable[str]) -> str:
    """One line saying that a bag was recorded before the sensor models (it has an ``odom``
    topic but no ``ground_truth/odom`` in that namespace), '' if it was not."""
    names = set(topic_names)
    old = sorted(n for n in names if _split(n)[1] == "odom"
                 and _split(n)[0] + "ground_truth/odom" not in names)
    if not old:
        return ""
    prefix = _split(old[0])[0]
    return (f"recorded before the sensor models (issue 12): its {old[0]} is the ground truth, "
            f"today's {prefix}ground_truth/odom (and its {prefix}motor_currents today's "
            f"{prefix}ground_truth/motor_currents)")


class BagMessage(NamedTuple):
    topic: str
    log_time: int
    publish_time: int
    data: bytes


def _damaged(path: Path, exc: BaseException | str) -> BagError:
    reason = exc if isinstance(exc, str) else (str(exc).splitlines() or [""])[0]
    reason = reason or type(exc).__name__
    return BagError(f"{path} is truncated or damaged ({reason}); "
                    f"'exoter bag recover {path.parent}' saves what is readable")


@dataclass
class Bag:
    """An opened bag: its folder, metadata, MCAP file and MCAP summary."""

    path: Path
    metadata: BagMetadata
    mcap_path: Path
    summary: Summary
    _stream: IO[bytes]

    @property
    def size_bytes(self) -> int:
        return self.mcap_path.stat().st_size

    @property
    def chunk_compressions(self) -> list[str]:
        """Compression of the MCAP chunks ('' = uncompressed), each named once."""
        seen: list[str] = []
        for index in self.summary.chunk_indexes:
            if index.compression not in seen:
                seen.append(index.compression)
        return seen

    def topic_names(self) -> list[str]:
        return [t.name for t in self.metadata.topics]

    def check_topics(self, topics: Iterable[str]) -> list[str]:
        """The requested topics, BagError naming any the bag does not hold."""
        wanted = list(dict.fromkeys(topics))
        unknown = [t for t in wanted if t not in self.topic_names()]
        note = legacy_ground_truth_note(self.topic_names())
        if note and any(_split(t)[1] in LEGACY_GROUND_TRUTH for t in unknown):
            raise BagError(f"{self.path}: no {', '.join(unknown)}: the bag was {note}")
        if unknown:
            raise BagError(f"topic{'s' if len(unknown) > 1 else ''} not in the bag: "
                           f"{', '.join(unknown)} (the bag has: {', '.join(self.topic_names())})")
        return wanted

    def messages(self, topics: Iterable[str] | None = None,
                 start_ns: int | None = None) -> Iterator[BagMessage]:
        """The messages (of ``topics``, from log time ``start_ns`` on) in log-time order."""
        wanted = None if topics is None else list(topics)
        try:
            self._stream.seek(0)
            reader = SeekingReader(self._stream, validate_crcs=True)
            for _schema, channel, message in reader.iter_messages(
                    topics=wanted, start_time=start_ns, log_time_order=True):
                yield BagMessage(channel.topic, message.log_time, message.publish_time,
                                 message.data)
        except BagError:
            raise
        except Exception as exc:
            raise _damaged(self.mcap_path, exc) from exc

    def close(self) -> None:
        self._stream.close()

    def __enter__(self) -> Bag:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def bag_folder(path: Path) -> Path:
    """The bag folder for a path given by a user (the folder or a file in it)."""
    if not path.exists():
        raise BagError(f"no bag at {path} (no such file or folder)")
    if path.is_file():
        if path.suffix != ".mcap":
            raise BagError(f"{path} is not a bag (give the bag folder, or its .mcap file)")
        return path.parent
    return path


def _read_summary(path: Path, stream: IO[bytes]) -> Summary:
    size = stream.seek(0, io.SEEK_END)
    stream.seek(0)
    if stream.read(len(MAGIC)) != MAGIC:
        raise _damaged(path, "no MCAP magic at its start")
    stream.seek(max(0, size - len(MAGIC)))
    if stream.read(len(MAGIC)) != MAGIC:
        raise _damaged(path, "no MCAP magic at its end: the recording did not finish")
    stream.seek(0)
    try:
        summary = SeekingReader(stream).get_summary()
    except Exception as exc:
        raise _damaged(path, exc) from exc
    if summary is None:
        raise _damaged(path, "no summary section")
    return summary


def open_bag(path: str | Path) -> Bag:
    """Open a bag folder (or its .mcap file) for reading; see the module docstring."""
    folder = bag_folder(Path(path))
    if not (folder / METADATA_FILE).exists():
        raise BagError(f"{folder} has no {METADATA_FILE}: not a bag, or an unfinished "
                       f"recording ('exoter bag recover {folder}' rebuilds it)")
    meta = read_metadata(folder)
    if meta.storage_identifier != "mcap":
        raise BagError(f"{folder}: storage '{meta.storage_identifier}' is not supported "
                       "(only mcap)")
    if len(meta.relative_file_paths) != 1:
        raise BagError(f"{folder}: {len(meta.relative_file_paths)} storage files; only "
                       "single-file bags are supported")
    if meta.compression_mode:
        raise BagError(f"{folder}: file/message compression ({meta.compression_mode}) is not "
                       "supported (MCAP chunk compression is)")
    mcap_path = folder / Path(meta.relative_file_paths[0]).name
    try:
        stream = open(mcap_path, "rb")
    except OSError as exc:
        raise BagError(f"{folder}: cannot open {mcap_path.name}: {exc.strerror}") from exc
    try:
        summary = _read_summary(mcap_path, stream)
    except BagError:
        stream.close()
        raise
    return Bag(folder, meta, mcap_path, summary, stream)
