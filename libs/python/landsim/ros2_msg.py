"""The ROS 2 message files of landsim's topics (docs/topic-contract.md "ROS 2 names"): what a ROS 2 user adds — a
package named `landsim` with these .msg files — to subscribe to a `landsim run --ros2` with `ros2 topic echo` or a
node. Made from our IDL by the parser that decodes the recording (recording.parse_idl), so they follow the IDL: the
same fields in the same order, hence the same CDR layout. The IDL → .msg mapping is ROS 2's own (the rosidl IDL
mapping read backwards): unsigned long → uint32, long long → int64, double → float64, boolean → bool,
string<N> → string<=N, T x[N] → T[N] x, sequence<T, N> → T[<=N]."""
import os

from .recording import parse_idl

_ROS2 = {"boolean": "bool", "octet": "byte", "char": "char", "short": "int16", "unsigned short": "uint16",
         "long": "int32", "unsigned long": "uint32", "long long": "int64", "unsigned long long": "uint64",
         "float": "float32", "double": "float64"}


def _field_type(t):
    if isinstance(t, str):
        return _ROS2.get(t) or t.rsplit("::", 1)[-1]  # a struct of the same package: its name
    if t[0] == "string":
        return "string" if t[1] is None else f"string<={t[1]}"
    if t[0] == "sequence":
        return f"{_field_type(t[1])}[{'' if t[2] is None else f'<={t[2]}'}]"
    return f"{_field_type(t[1])}[{t[2]}]"


def msg_files(idl_texts):
    """{"VehicleState.msg": text, ...} of the structs of the IDL texts."""
    structs = {}
    for text in idl_texts:
        structs.update(parse_idl(text))
    return {name.rsplit("::", 1)[-1] + ".msg": "".join(f"{_field_type(t)} {member}\n" for member, t in members)
            for name, members in structs.items()}


def write_msg_files(idl_dir, out_dir):
    """The .msg files of every struct of idl_dir's .idl files, in out_dir (made if missing); their names."""
    texts = []
    for f in sorted(os.listdir(idl_dir)):
        if f.endswith(".idl"):
            with open(os.path.join(idl_dir, f), encoding="utf-8") as idl:
                texts.append(idl.read())
    os.makedirs(out_dir, exist_ok=True)
    files = msg_files(texts)
    for name, text in files.items():
        with open(os.path.join(out_dir, name), "w", encoding="utf-8") as out:
            out.write(text)
    return sorted(files)
