"""A run's recording of every topic read back (issue 16, docs/recording.md): recording.db's samples decoded into
pandas DataFrames by the IDL the database holds beside them, so that no generated code is needed. The decoder knows
the IDL our topics use — modules, structs, typedefs, (unsigned) long, long long, double, boolean, octet, bounded
strings, fixed arrays, bounded sequences — and plain CDR (XCDR1, little or big endian by the encapsulation header),
the layout Fast DDS writes: each primitive aligned to its size from the start of the CDR body."""
import os
import re
import sqlite3
import struct

import pandas as pd

_PRIMITIVES = {  # IDL type -> (struct format, size)
    "boolean": ("?", 1), "octet": ("B", 1), "char": ("c", 1),
    "short": ("h", 2), "unsigned short": ("H", 2),
    "long": ("i", 4), "unsigned long": ("I", 4), "float": ("f", 4),
    "long long": ("q", 8), "unsigned long long": ("Q", 8), "double": ("d", 8),
}


def parse_idl(text):
    """{"landsim::msg::VehicleState": [(member, type), ...], ...} from IDL text (typedefs resolved). A member's type
    is a primitive name, ("string", bound), ("sequence", element, bound), ("array", element, n) or a struct's full
    name; a bound is None when there is none."""
    text = re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"@\w+(\([^)]*\))?", "", text)  # annotations (@key) change nothing in the layout
    tokens = re.findall(r"[A-Za-z_][A-Za-z_0-9]*|\d+|::|[{}<>;,\[\]]", text)
    structs, typedefs, scope, i = {}, {}, [], 0

    def full(name):
        return "::".join(scope + [name])

    def resolve(name):
        for depth in range(len(scope), -1, -1):
            candidate = "::".join(scope[:depth] + [name])
            if candidate in structs or candidate in typedefs:
                return candidate
        raise ValueError(f"IDL: unknown type {name!r}")

    def type_at(i):
        words = []
        while tokens[i] in ("unsigned", "long", "short", "double", "float", "boolean", "octet", "char"):
            words.append(tokens[i])
            i += 1
        if words:
            if " ".join(words) not in _PRIMITIVES:
                raise ValueError(f"IDL: unknown type {' '.join(words)!r}")
            return " ".join(words), i
        if tokens[i] == "string":
            i += 1
            if tokens[i] == "<":
                return ("string", int(tokens[i + 1])), i + 3  # < N >
            return ("string", None), i
        if tokens[i] == "sequence":
            element, i = type_at(i + 2)
            bound = None
            if tokens[i] == ",":
                bound, i = int(tokens[i + 1]), i + 2
            return ("sequence", element, bound), i + 1
        name = tokens[i]
        i += 1
        while tokens[i] == "::":
            name += "::" + tokens[i + 1]
            i += 2
        resolved = resolve(name)
        return typedefs.get(resolved, resolved), i

    while i < len(tokens):
        t = tokens[i]
        if t == "module":
            scope.append(tokens[i + 1])
            i += 3
        elif t == "}":
            if scope:
                scope.pop()
            i += 1
        elif t == "struct":
            name = full(tokens[i + 1])
            i += 3
            members = []
            while tokens[i] != "}":
                member_type, i = type_at(i)
                member = tokens[i]
                i += 1
                if tokens[i] == "[":
                    member_type = ("array", member_type, int(tokens[i + 1]))
                    i += 3
                members.append((member, member_type))
                i += 1  # ;
            structs[name] = members
            i += 2  # } ;
        elif t == "typedef":
            member_type, i = type_at(i + 1)
            typedefs[full(tokens[i])] = member_type
            i += 2
        else:
            i += 1
    return structs


class _Reader:
    def __init__(self, data, structs):
        if len(data) < 4 or data[0] != 0 or data[1] not in (0, 1):
            raise ValueError(f"not a plain CDR payload (encapsulation {data[:4].hex()})")
        self.order = "<" if data[1] == 1 else ">"
        self.body, self.at, self.structs = data[4:], 0, structs

    def primitive(self, name):
        fmt, size = _PRIMITIVES[name]
        self.at += -self.at % size
        (value,) = struct.unpack_from(self.order + fmt, self.body, self.at)
        self.at += size
        return value

    def value(self, t):
        if isinstance(t, str) and t in _PRIMITIVES:
            return self.primitive(t)
        if isinstance(t, str):
            return {name: self.value(member) for name, member in self.structs[t]}
        if t[0] == "string":
            n = self.primitive("unsigned long")
            text = self.body[self.at:self.at + n].rstrip(b"\0").decode("utf-8", "replace")
            self.at += n
            return text
        if t[0] == "sequence":
            return [self.value(t[1]) for _ in range(self.primitive("unsigned long"))]
        return [self.value(t[1]) for _ in range(t[2])]


def decode(data, type_name, structs):
    """One payload (bytes) of `type_name` as a dict; refused when its bytes and the IDL do not agree."""
    r = _Reader(bytes(data), structs)
    sample = r.value(type_name)
    if len(r.body) - r.at > 3:  # CDR pads the payload to a multiple of 4
        raise ValueError(f"{type_name}: {len(r.body) - r.at} bytes after the sample")
    return sample


def _flat(sample, prefix=""):
    out = {}
    for k, v in sample.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        elif isinstance(v, list) and v and not isinstance(v[0], (dict, list)) and len(v) <= 16:
            out.update({f"{prefix}{k}[{i}]": x for i, x in enumerate(v)})
        else:
            out[prefix + k] = v
    return out


def load_recording(folder):
    """{topic name: DataFrame} of recording.db in the run `folder`: one row a sample in the order recorded, its
    `timestamp` (ns since the epoch, the writer's) first, then the fields (arrays of up to 16 numbers as x[0]…,
    nested structs as a.b, longer or nested sequences as lists)."""
    path = os.path.join(folder, "recording.db")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{folder}: no recording.db (an in-process run, or a run older than issue 16)")
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        structs = {}
        for (idl,) in db.execute("SELECT encoded_message_definition FROM message_definitions"):
            structs.update(parse_idl(idl))
        topics = {}
        for topic_id, name, type_name in db.execute("SELECT id, name, type FROM topics ORDER BY id").fetchall():
            rows = [{"timestamp": ts, **_flat(decode(data, type_name, structs))}
                    for ts, data in db.execute("SELECT timestamp, data FROM messages WHERE topic_id = ? ORDER BY id",
                                               (topic_id,))]
            frame = pd.DataFrame(rows)
            frame.attrs["type"] = type_name
            frame.attrs["file"] = path
            topics[name] = frame
        return topics
    finally:
        db.close()
