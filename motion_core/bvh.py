"""BVH (Biovision hierarchy) reading and writing, for files from any exporter.

Accepted: any Euler order per joint, position channels on any joint, ``End Site``
blocks, several roots, a dummy root above the hips, tabs, CRLF or CR line ends, blank
lines, a UTF-8 byte-order mark, scientific notation, channel names in any letter case,
``{`` on the joint's line, joint names with spaces. Everything else is an error that
names the file, the line and what was expected (:class:`MotionFormatError`).

The frame block is parsed with ``numpy.loadtxt`` (C speed); only when that fails is the
block rescanned line by line to say exactly where and why.
"""
from __future__ import annotations

import io
import os
import re
from pathlib import Path

import numpy as np

from ._checks import short_repr
from .clip import MotionClip
from .errors import MotionFormatError, ParameterError
from .skeleton import ALL_CHANNELS, Skeleton, canonical_channel

__all__ = ["read_bvh", "write_bvh", "parse_bvh"]

_FRAMES_RE = re.compile(r"^\s*frames\s*:?\s*(\S*)\s*$", re.IGNORECASE)
_FRAME_TIME_RE = re.compile(r"^\s*frame\s+time\s*:?\s*(\S*)\s*$", re.IGNORECASE)


def read_bvh(path: str | os.PathLike, *, name: str | None = None) -> MotionClip:
    """Read a BVH file.

    Parameters
    ----------
    path : path-like
        The BVH file: its HIERARCHY (the skeleton) and MOTION (one line of channel values
        per frame) sections.
    name : str, optional
        Clip name; the file stem by default.

    Returns
    -------
    MotionClip
        ``values`` has shape (n_frames, n_dofs) in file column order (degrees and file
        units); ``fps`` is ``1 / Frame Time``; ``metadata`` holds ``source`` and
        ``up_axis`` ("y", the BVH convention).

    Raises
    ------
    MotionFormatError
        If the file cannot be read or is not valid BVH; the message names the line and
        what was expected there. Text that is not UTF-8 is read as Latin-1.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise MotionFormatError(f"cannot read file: {exc.strerror}", path) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")
    return parse_bvh(text, source=path, name=name or path.stem)


def parse_bvh(text: str, *, source: str | os.PathLike = "<string>", name: str = "clip") -> MotionClip:
    """Parse BVH text; ``source`` is only used in error messages and metadata.

    Parameters
    ----------
    text : str
        The whole file; any line ends, a leading byte-order mark is dropped.
    source : str or path-like
        Where the text comes from.
    name : str
        Clip name.

    Returns
    -------
    MotionClip
        As :func:`read_bvh`.

    Raises
    ------
    MotionFormatError
        If the hierarchy or the frame block is malformed (unbalanced braces, unknown or
        repeated channels, duplicate joint names, a frame count that does not match, values
        that are not finite numbers, ...).

    Examples
    --------
    >>> clip = parse_bvh('''HIERARCHY
    ... ROOT Hips
    ... {
    ...   OFFSET 0 0 0
    ...   CHANNELS 4 Xposition Yposition Zposition Yrotation
    ...   End Site
    ...   {
    ...     OFFSET 0 10 0
    ...   }
    ... }
    ... MOTION
    ... Frames: 2
    ... Frame Time: 0.04
    ... 0 90 0 0
    ... 1 90 0 45
    ... ''', name="tiny")
    >>> clip
    MotionClip('tiny', 2 frames at 25 fps, 1 joints, 4 DOFs)
    >>> clip.dof_names[-1]
    'Hips.Yrotation'
    """
    text = text[1:] if text.startswith("\ufeff") else text
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    parser = _HierarchyParser(lines, source)
    skeleton, motion_line = parser.parse()
    values, fps = _parse_motion(lines, motion_line, skeleton, source)
    return MotionClip(skeleton=skeleton, values=values, fps=fps, name=name,
                      metadata={"source": str(source), "up_axis": "y", "format": "bvh"})


class _HierarchyParser:
    """Recursive-descent parser over (token, line) pairs of the HIERARCHY section."""

    def __init__(self, lines, source):
        self.lines = lines
        self.source = source
        self.tokens = []  # (token, 1-based line)
        self.motion_line = None
        for i, line in enumerate(lines):
            stripped = line.strip()
            if stripped.upper() == "MOTION":
                self.motion_line = i
                break
            # keep braces as their own tokens even when glued to a word ("Hips{")
            for tok in stripped.replace("{", " { ").replace("}", " } ").split():
                self.tokens.append((tok, i + 1))
        self.pos = 0
        self.names, self.parents, self.offsets, self.channels, self.end_sites = [], [], [], [], []
        self.first_line = {}

    def error(self, reason, line=None):
        raise MotionFormatError(reason, self.source, line)

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else (None, None)

    def take(self, what):
        if self.pos >= len(self.tokens):
            last = self.tokens[-1][1] if self.tokens else None
            where = "MOTION section" if self.motion_line is not None else "end of file"
            self.error(f"unexpected {where} while reading the hierarchy: expected {what} "
                       f"(truncated file or unbalanced braces)", last)
        tok = self.tokens[self.pos]
        self.pos += 1
        return tok

    def parse(self):
        if not self.tokens:
            self.error("empty file: expected HIERARCHY", 1)
        tok, line = self.take("HIERARCHY")
        if tok.upper() != "HIERARCHY":
            self.error(f"expected HIERARCHY, got {short_repr(tok)}", line)
        if self.peek()[0] is None:
            self.error("no ROOT joint after HIERARCHY", line)
        while self.peek()[0] is not None:
            tok, line = self.take("ROOT")
            if tok.upper() == "}":
                self.error("'}' without a matching '{'", line)
            if tok.upper() != "ROOT":
                self.error(f"expected ROOT, got {short_repr(tok)}", line)
            self.joint(parent=-1, line=line)
        if self.motion_line is None:
            self.error("no MOTION section: the file is truncated", len(self.lines))
        skeleton = Skeleton(names=tuple(self.names), parents=tuple(self.parents),
                            offsets=np.array(self.offsets).reshape(-1, 3),
                            channels=tuple(self.channels), end_sites=tuple(self.end_sites))
        return skeleton, self.motion_line

    def name_tokens(self, line):
        # the name is every token on the keyword's line up to an optional '{'
        parts = []
        while self.peek()[1] == line and self.peek()[0] != "{":
            parts.append(self.take("joint name")[0])
        return " ".join(parts)

    def joint(self, parent, line):
        """A joint and everything below it, read with an explicit stack (no recursion: a
        hierarchy of any depth is read, or refused with a message)."""
        stack = [self.open_joint(parent, line)]
        while stack:
            index, name, opened = stack[-1]
            tok, tline = self.take(f"'}}' closing joint {short_repr(name)} (opened at line {opened})")
            key = tok.upper()
            if key == "}":
                if self.offsets[index] is None:
                    self.error(f"joint {short_repr(name)} has no OFFSET", opened)
                stack.pop()
            elif key == "OFFSET":
                self.offsets[index] = self.numbers(3, "OFFSET", tline)
            elif key == "CHANNELS":
                self.channels[index] = self.channel_list(name, tline)
            elif key == "JOINT":
                stack.append(self.open_joint(index, tline))
            elif key == "END":
                site, sline = self.take("Site")
                if site.upper() != "SITE":
                    self.error(f"expected 'End Site', got 'End {short_repr(site)}'", sline)
                if self.end_sites[index] is not None:
                    self.error(f"joint {short_repr(name)} has two End Site blocks", tline)
                self.end_sites[index] = self.end_site(tline)
            elif key == "{":
                self.error("unexpected '{' (unbalanced braces)", tline)
            else:
                self.error(f"unexpected {short_repr(tok)} in joint {short_repr(name)}; expected OFFSET, CHANNELS, "
                           f"JOINT, End Site or '}}'", tline)

    def open_joint(self, parent, line):
        """Read a joint's name and its '{'; returns (index, name, line)."""
        name = self.name_tokens(line)
        if not name:
            self.error("joint without a name", line)
        if name in self.first_line:
            self.error(f"duplicate joint name {short_repr(name)} (first defined at line {self.first_line[name]})", line)
        self.first_line[name] = line
        index = len(self.names)
        self.names.append(name)
        self.parents.append(parent)
        self.offsets.append(None)
        self.channels.append(())
        self.end_sites.append(None)
        self.expect_open(name)
        return index, name, line

    def expect_open(self, what):
        tok, line = self.take(f"'{{' after {short_repr(what)}")
        if tok != "{":
            self.error(f"expected '{{' after {short_repr(what)}, got {short_repr(tok)}", line)

    def end_site(self, line):
        self.expect_open("End Site")
        offset = np.zeros(3)
        while True:
            tok, tline = self.take(f"'}}' closing the End Site opened at line {line}")
            if tok == "}":
                return offset
            if tok.upper() == "OFFSET":
                offset = self.numbers(3, "OFFSET", tline)
            else:
                self.error(f"unexpected {short_repr(tok)} in End Site; expected OFFSET or '}}'", tline)

    def numbers(self, count, field, line):
        out = []
        for k in range(count):
            tok, tline = self.take(f"{count} numbers after {field}")
            if tline != line:
                self.error(f"{field} needs {count} numbers, got {k}", line)
            try:
                value = float(tok)
            except ValueError:
                self.error(f"{field} value {k + 1} is not a number: {short_repr(tok)}", line)
            if not np.isfinite(value):
                self.error(f"{field} value {k + 1} is {tok}; values must be finite", line)
            out.append(value)
        if self.peek()[1] == line and self.peek()[0] not in ("{", "}"):
            self.error(f"{field} needs {count} numbers, got more: {short_repr(self.peek()[0])}", line)
        return out

    def channel_list(self, joint, line):
        tok, _ = self.take("the number of channels")
        try:
            count = int(tok)
        except ValueError:
            self.error(f"CHANNELS must start with a count, got {short_repr(tok)}", line)
        if count < 0 or count > 6:
            self.error(f"CHANNELS count must be 0 to 6, got {count}", line)
        chans = []
        while self.peek()[1] == line and self.peek()[0] not in ("{", "}"):
            raw, _ = self.take("a channel name")
            canon = canonical_channel(raw)
            if canon is None:
                self.error(f"unknown channel {short_repr(raw)} for joint {short_repr(joint)}; allowed: {', '.join(ALL_CHANNELS)}", line)
            if canon in chans:
                self.error(f"channel {canon} listed twice for joint {short_repr(joint)}", line)
            chans.append(canon)
        if len(chans) != count:
            self.error(f"CHANNELS says {count} channels for joint {short_repr(joint)}, lists {len(chans)}", line)
        return tuple(chans)


def _parse_motion(lines, motion_line, skeleton, source):
    """Parse ``Frames:``, ``Frame Time:`` and the frame block after the MOTION line."""
    i = motion_line + 1
    header = {}
    for key, regex, label in (("frames", _FRAMES_RE, "Frames:"), ("time", _FRAME_TIME_RE, "Frame Time:")):
        while i < len(lines) and not lines[i].strip():
            i += 1
        if i >= len(lines):
            raise MotionFormatError(f"file ends before '{label}': the file is truncated", source, i)
        match = regex.match(lines[i])
        if not match:
            raise MotionFormatError(f"expected '{label}', got {lines[i].strip()[:40]!r}", source, i + 1)
        header[key] = (match.group(1), i + 1)
        i += 1
    frames_text, frames_line = header["frames"]
    try:
        n_frames = int(frames_text)
    except ValueError:
        raise MotionFormatError(f"Frames: must be a whole number, got {short_repr(frames_text)}", source, frames_line) from None
    if n_frames <= 0:
        raise MotionFormatError(f"Frames: {n_frames}: a clip needs at least one frame", source, frames_line)
    time_text, time_line = header["time"]
    if not time_text:
        raise MotionFormatError("Frame Time: is missing its value", source, time_line)
    try:
        frame_time = float(time_text)
    except ValueError:
        raise MotionFormatError(f"Frame Time: must be a number, got {short_repr(time_text)}", source, time_line) from None
    if not np.isfinite(frame_time) or frame_time <= 0:
        raise MotionFormatError(f"Frame Time: must be a positive number of seconds, got {time_text}", source, time_line)

    n_dofs = skeleton.n_dofs
    body = [(k + 1, line) for k, line in enumerate(lines[i:], start=i) if line.strip()]
    if len(body) < n_frames:
        last = body[-1][0] if body else time_line
        raise MotionFormatError(f"truncated: the header says {n_frames} frames, the file has {len(body)}",
                                source, last)
    if len(body) > n_frames:
        raise MotionFormatError(f"the header says {n_frames} frames, but more frame lines follow",
                                source, body[n_frames][0])
    if n_dofs == 0:
        raise MotionFormatError("the hierarchy declares no CHANNELS: there is no motion to read",
                                source, frames_line)
    values = _fast_values(body, n_dofs)
    if values is None:
        _explain_bad_frames(body, n_dofs, skeleton, source)  # always raises
    if not np.all(np.isfinite(values)):
        row, col = np.argwhere(~np.isfinite(values))[0]
        raise MotionFormatError(
            f"value {col + 1} ({skeleton.dof_names[col]}) is {values[row, col]}; values must be finite",
            source, body[row][0])
    return values, 1.0 / frame_time


def _fast_values(body, n_dofs):
    try:
        values = np.loadtxt(io.StringIO("\n".join(line for _, line in body)), dtype=np.float64,
                            ndmin=2, comments=None)
    except ValueError:
        return None
    if values.shape != (len(body), n_dofs):
        return None
    return values


def _explain_bad_frames(body, n_dofs, skeleton, source):
    for number, line in body:
        tokens = line.split()
        if len(tokens) != n_dofs:
            raise MotionFormatError(f"expected {n_dofs} channel values, got {len(tokens)}", source, number)
        for k, tok in enumerate(tokens):
            try:
                float(tok)
            except ValueError:
                raise MotionFormatError(
                    f"value {k + 1} ({skeleton.dof_names[k]}) is not a number: {tok!r}", source, number) from None
    raise MotionFormatError("frame data could not be read", source, body[0][0])


def depth_first(clip: MotionClip) -> MotionClip:
    """The same clip with joints (and their DOF columns) in depth-first order, the order
    BVH files list them in. Returns ``clip`` itself when it is already in that order.

    Parameters
    ----------
    clip : MotionClip
        A clip whose joints may be in any parent-before-child order (one read from ASF/AMC
        or built in code).

    Returns
    -------
    MotionClip
    """
    sk = clip.skeleton
    order = []

    def visit(j):
        order.append(j)
        for c in sk.children(j):
            visit(c)

    for j, p in enumerate(sk.parents):
        if p < 0:
            visit(j)
    if order == list(range(sk.n_joints)):
        return clip
    new_index = {old: new for new, old in enumerate(order)}
    skeleton = Skeleton(names=tuple(sk.names[j] for j in order),
                        parents=tuple(-1 if sk.parents[j] < 0 else new_index[sk.parents[j]] for j in order),
                        offsets=sk.offsets[order], channels=tuple(sk.channels[j] for j in order),
                        rotation_orders=tuple(sk.rotation_orders[j] for j in order),
                        end_sites=tuple(sk.end_sites[j] for j in order),
                        axes=None if sk.axes is None else sk.axes[order])
    columns = [c for j in order for c in sk.joint_columns(j)]
    return clip.with_values(clip.values[:, columns], skeleton=skeleton)


def _channels_in_rotation_order(clip: MotionClip) -> MotionClip:
    """BVH has no field for the Euler order: it is the order the rotation channels are
    listed in. Reorder a joint's channels (and columns) where the two disagree."""
    sk = clip.skeleton
    channels, columns, changed = [], [], False
    for j in range(sk.n_joints):
        chans = sk.channels[j]
        rot = [c for c in chans if c.endswith("rotation")]
        wanted = [f"{a}rotation" for a in sk.rotation_orders[j] if f"{a}rotation" in rot]
        new = list(chans)
        if rot != wanted:
            changed = True
            new = [c for c in chans if c.endswith("position")] + wanted
        channels.append(tuple(new))
        start = sk.joint_columns(j).start
        columns += [start + chans.index(c) for c in new]
    if not changed:
        return clip
    skeleton = Skeleton(names=sk.names, parents=sk.parents, offsets=sk.offsets, channels=tuple(channels),
                        end_sites=sk.end_sites)
    return clip.with_values(clip.values[:, columns], skeleton=skeleton)


def write_bvh(clip: MotionClip, path: str | os.PathLike, *, precision: int = 10) -> Path:
    """Write a clip as BVH (LF line ends, two-space indent, ``precision`` significant digits).

    A skeleton with ASF-style ``axes`` is first re-expressed with plain ZXY Euler
    channels, because BVH has no place for a fixed pre-rotation.

    Returns the path written.

    Parameters
    ----------
    clip : MotionClip
        The clip to write: its skeleton becomes the HIERARCHY, its values (degrees, skeleton
        units) the MOTION lines.
    path : str or path-like
        The file; its folders are created. An existing file is overwritten in place.
    precision : int
        Significant digits of every number.

    Returns
    -------
    Path

    Raises
    ------
    ParameterError
        If the clip has no channels.
    OSError
        If the file cannot be written.

    Notes
    -----
    Joints are written depth-first and each joint's rotation channels in its Euler order
    (BVH has no other field for it); a leaf without an end site gets a zero ``End Site``.
    """
    from .asf_amc import bake_axes  # local import: asf_amc imports this module's siblings

    if clip.skeleton.axes is not None:
        clip = bake_axes(clip)
    if clip.n_dofs == 0:
        raise ParameterError(f"clip {clip.name!r} has no channels; BVH needs at least one")
    clip = _channels_in_rotation_order(depth_first(clip))
    path = Path(path)
    sk = clip.skeleton
    fmt = f"%.{int(precision)}g"
    out = ["HIERARCHY"]

    def num(x):
        return fmt % (0.0 if x == 0 else x)  # no "-0"

    def emit(j, depth):
        pad = "  " * depth
        kind = "ROOT" if sk.parents[j] < 0 else "JOINT"
        out.append(f"{pad}{kind} {sk.names[j]}")
        out.append(pad + "{")
        out.append(f"{pad}  OFFSET " + " ".join(num(v) for v in sk.offsets[j]))
        if sk.channels[j]:
            out.append(f"{pad}  CHANNELS {len(sk.channels[j])} " + " ".join(sk.channels[j]))
        for c in sk.children(j):
            emit(c, depth + 1)
        if sk.end_sites[j] is not None:
            out.extend([f"{pad}  End Site", pad + "  {",
                        f"{pad}    OFFSET " + " ".join(num(v) for v in sk.end_sites[j]), pad + "  }"])
        elif not sk.children(j):
            # BVH readers expect a leaf to end in an End Site
            out.extend([f"{pad}  End Site", pad + "  {", f"{pad}    OFFSET 0 0 0", pad + "  }"])
        out.append(pad + "}")

    for j, p in enumerate(sk.parents):
        if p < 0:
            emit(j, 0)
    out.extend(["MOTION", f"Frames: {clip.n_frames}", f"Frame Time: {1.0 / clip.fps!r}"])
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(out) + "\n")
        np.savetxt(fh, clip.values + 0.0, fmt=fmt, delimiter=" ")
    return path
