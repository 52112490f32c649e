#!/usr/bin/env python3
"""windpitch_idlgen: the vendor-neutral side of idl/windpitch.idl.

fastddsgen and idlc generate each vendor's own types. This generator reads the
same IDL and writes what binds them to one vendor-neutral C++ type per topic,
so that no field list is ever written by hand:

  include/windpitch/msg/windpitch.hpp  plain structs (trivially copyable, no
                                       allocation), enums with their names, a
                                       field visitor, equality, topic traits
  src/topics.cpp                       each topic's descriptor for the bus
  src/fastdds_hooks.cpp                neutral <-> fastddsgen class copies
  src/cyclonedds_hooks.cpp             the idlc descriptor, with compile-time
                                       proof that the neutral struct has the
                                       idlc struct's memory layout

It accepts the subset of IDL the project uses (modules, enums, @final structs
of primitives, fixed arrays of primitives, bounded strings and enums, @key)
and stops with file:line and a reason on anything else.
"""
import argparse
import os
import re
import sys

PRIMITIVES = {
    # IDL type: (C++ type, kind)
    "boolean": ("bool", "bool"),
    "octet": ("std::uint8_t", "int"),
    "char": ("char", "int"),
    "short": ("std::int16_t", "int"),
    "unsigned short": ("std::uint16_t", "int"),
    "long": ("std::int32_t", "int"),
    "unsigned long": ("std::uint32_t", "int"),
    "long long": ("std::int64_t", "int"),
    "unsigned long long": ("std::uint64_t", "int"),
    "float": ("float", "float"),
    "double": ("double", "float"),
}


class IdlError(Exception):
    pass


class Field:
    def __init__(self, name, idl_type, cpp_type, kind, array, is_key, comment, line):
        self.name, self.idl_type, self.cpp_type = name, idl_type, cpp_type
        self.kind, self.array, self.is_key = kind, array, is_key
        self.comment, self.line = comment, line


class Struct:
    def __init__(self, name, comment):
        self.name, self.comment, self.fields = name, comment, []


class Enum:
    def __init__(self, name, comment):
        self.name, self.comment, self.values = name, comment, []


def strip_block_comments(text):
    # Keep line numbers: replace each block comment by as many newlines.
    return re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)


def parse(path):
    with open(path, encoding="utf-8") as f:
        lines = strip_block_comments(f.read()).split("\n")
    module, structs, enums = None, [], []
    pending_comment, current, depth = [], None, 0
    where = lambda n: "%s:%d" % (path, n)
    for number, raw in enumerate(lines, 1):
        code, _, comment = raw.partition("//")
        code, comment = code.strip(), comment.strip()
        if not code:
            if comment and current is None:
                pending_comment.append(comment)
            elif not comment:
                pending_comment = []
            continue
        m = re.fullmatch(r"module\s+(\w+)\s*\{", code)
        if m:
            if module is not None:
                raise IdlError(where(number) + ": one module only")
            module, depth = m.group(1), 1
            continue
        m = re.fullmatch(r"enum\s+(\w+)\s*\{", code)
        if m:
            current = Enum(m.group(1), " ".join(pending_comment))
            enums.append(current)
            continue
        m = re.fullmatch(r"(@\w+\s+)*struct\s+(\w+)\s*\{", code)
        if m:
            if "@final" not in code:
                raise IdlError(where(number) + ": struct %s must be @final (see docs/topics.md)" % m.group(2))
            current = Struct(m.group(2), " ".join(pending_comment))
            structs.append(current)
            pending_comment = []
            continue
        if code == "};":
            if current is not None:
                current = None
            else:
                depth -= 1
            pending_comment = []
            continue
        if isinstance(current, Enum):
            m = re.fullmatch(r"(\w+)\s*,?", code)
            if not m:
                raise IdlError(where(number) + ": enumerator expected, got '%s'" % code)
            current.values.append((m.group(1), comment))
            continue
        if isinstance(current, Struct):
            current.fields.append(parse_field(code, comment, number, where, enums))
            continue
        raise IdlError(where(number) + ": not understood: '%s'" % code)
    if module is None or depth != 0 or current is not None:
        raise IdlError(path + ": unbalanced module or struct")
    for s in structs:
        if not s.fields:
            raise IdlError("%s: struct %s has no fields" % (path, s.name))
    return module, enums, structs


def parse_field(code, comment, number, where, enums):
    m = re.fullmatch(r"(@key\s+)?(.+?)\s+(\w+)\s*(\[\s*(\d+)\s*\])?\s*;", code)
    if not m:
        raise IdlError(where(number) + ": field expected, got '%s'" % code)
    is_key, idl_type, name, array = bool(m.group(1)), " ".join(m.group(2).split()), m.group(3), m.group(5)
    array = int(array) if array else None
    enum_names = {e.name for e in enums}
    s = re.fullmatch(r"string\s*<\s*(\d+)\s*>", idl_type)
    if idl_type in PRIMITIVES:
        cpp_type, kind = PRIMITIVES[idl_type]
    elif s:
        cpp_type, kind = "FixedString<%s>" % s.group(1), "string"
        if array:
            raise IdlError(where(number) + ": arrays of strings are not supported")
    elif idl_type in enum_names:
        cpp_type, kind = idl_type, "enum"
        if array:
            raise IdlError(where(number) + ": arrays of enums are not supported")
    elif idl_type == "string":
        raise IdlError(where(number) + ": unbounded strings are not allowed: use string<N>")
    else:
        raise IdlError(where(number) + ": type '%s' is not supported" % idl_type)
    if is_key and (array or kind == "float"):
        raise IdlError(where(number) + ": a key must be an integer, an enum or a bounded string")
    return Field(name, idl_type, cpp_type, kind, array, is_key, comment, number)


def field_type(f):
    return "std::array<%s, %d>" % (f.cpp_type, f.array) if f.array else f.cpp_type


HEADER_BANNER = "// Generated by tools/idlgen/windpitch_idlgen.py from %s. Do not edit.\n"


def neutral_header(module, enums, structs, idl_name):
    out = [HEADER_BANNER % idl_name, "#pragma once\n",
           "#include <array>\n#include <cstddef>\n#include <cstdint>\n",
           '#include "windpitch/msg/fixed_string.hpp"\n#include "windpitch/msg/enum_names.hpp"\n',
           "namespace %s::bus {\nstruct TopicDescriptor;\n}\n" % module,
           "namespace %s::msg {\n" % module]
    for e in enums:
        if e.comment:
            out.append("// %s\n" % e.comment)
        out.append("enum class %s : std::int32_t {\n" % e.name)
        for i, (v, c) in enumerate(e.values):
            out.append("  %s = %d,%s\n" % (v, i, ("  // " + c) if c else ""))
        out.append("};\n\n")
        out.append("template <>\nstruct EnumNames<%s> {\n" % e.name)
        out.append("  static constexpr std::array<const char*, %d> names{{%s}};\n" %
                   (len(e.values), ", ".join('"%s"' % v for v, _ in e.values)))
        out.append("};\n\n")
    for s in structs:
        if s.comment:
            out.append("// %s\n" % s.comment)
        out.append("struct %s {\n" % s.name)
        for f in s.fields:
            init = "{}"
            out.append("  %s %s%s;%s\n" % (field_type(f), f.name, init, ("  // " + f.comment) if f.comment else ""))
        out.append("};\n\n")
        for const in ("", "const "):
            out.append("// Calls visitor(name, member) for every field, in IDL order.\n")
            out.append("template <class Visitor>\nvoid visit_fields(%s%s& sample, Visitor&& visitor) {\n" % (const, s.name))
            for f in s.fields:
                out.append('  visitor("%s", sample.%s);\n' % (f.name, f.name))
            out.append("}\n\n")
        out.append("inline bool operator==(const %s& a, const %s& b) {\n  return " % (s.name, s.name))
        out.append("\n      && ".join("a.%s == b.%s" % (f.name, f.name) for f in s.fields))
        out.append(";\n}\n")
        out.append("inline bool operator!=(const %s& a, const %s& b) { return !(a == b); }\n\n" % (s.name, s.name))
    out.append("template <class T>\nstruct TopicTraits;\n\n")
    for s in structs:
        keys = [f.name for f in s.fields if f.is_key]
        out.append("template <>\nstruct TopicTraits<%s> {\n" % s.name)
        out.append('  static constexpr const char* name = "%s";\n' % s.name)
        out.append('  static constexpr const char* type_name = "%s::%s";\n' % (module, s.name))
        out.append("  static constexpr std::array<const char*, %d> keys{{%s}};\n" %
                   (len(keys), ", ".join('"%s"' % k for k in keys)))
        out.append("  static constexpr bool keyed_by_turbine = %s;\n" % ("true" if "turbine_id" in keys else "false"))
        out.append("  static const ::%s::bus::TopicDescriptor& descriptor();\n};\n\n" % module)
    out.append("template <class T>\nstruct TopicTag {\n  using type = T;\n};\n\n")
    out.append("inline constexpr std::size_t topic_count = %d;\n\n" % len(structs))
    out.append("// Calls f(TopicTag<T>{}) for every topic type T, in IDL order.\n")
    out.append("template <class F>\nvoid for_each_topic(F&& f) {\n")
    for s in structs:
        out.append("  f(TopicTag<%s>{});\n" % s.name)
    out.append("}\n\n}  // namespace %s::msg\n" % module)
    return "".join(out)


def topics_source(module, structs, idl_name):
    out = [HEADER_BANNER % idl_name,
           '#include "windpitch/msg/windpitch.hpp"\n#include "windpitch/bus/topic_descriptor.hpp"\n\n',
           "namespace %s::bus::detail {\n" % module]
    for s in structs:
        out.append("extern const FastddsTypeHooks fastdds_hooks_%s;\n" % s.name)
        out.append("extern const CycloneddsTypeHooks cyclonedds_hooks_%s;\n" % s.name)
    out.append("}  // namespace %s::bus::detail\n\nnamespace %s::msg {\n" % (module, module))
    for s in structs:
        out.append("const bus::TopicDescriptor& TopicTraits<%s>::descriptor() {\n" % s.name)
        out.append('  static const bus::TopicDescriptor d{"%s/%s", "%s::%s", sizeof(%s),\n'
                   "                                      &bus::detail::fastdds_hooks_%s,\n"
                   "                                      &bus::detail::cyclonedds_hooks_%s};\n  return d;\n}\n\n"
                   % (module, s.name, module, s.name, s.name, s.name, s.name))
    out.append("}  // namespace %s::msg\n" % module)
    return "".join(out)


def fastdds_source(module, structs, idl_name, idl_stem):
    out = [HEADER_BANNER % idl_name,
           '#include "%s.h"\n#include "%sPubSubTypes.h"\n\n' % (idl_stem, idl_stem),
           '#include "windpitch/msg/windpitch.hpp"\n#include "fastdds/type_hooks.hpp"\n\n',
           "namespace %s::bus::detail {\nnamespace {\n\n" % module]
    for s in structs:
        vendor = "::%s::%s" % (module, s.name)
        out.append("void %s_to_vendor(const void* from, void* to) {\n" % s.name)
        out.append("  const auto& n = *static_cast<const msg::%s*>(from);\n" % s.name)
        out.append("  auto& v = *static_cast<%s*>(to);\n" % vendor)
        for f in s.fields:
            if f.kind == "string":
                out.append("  v.%s() = n.%s.c_str();\n" % (f.name, f.name))
            elif f.kind == "enum":
                out.append("  v.%s(static_cast<::%s::%s>(n.%s));\n" % (f.name, module, f.cpp_type, f.name))
            else:
                out.append("  v.%s(n.%s);\n" % (f.name, f.name))
        out.append("}\n\n")
        out.append("void %s_from_vendor(const void* from, void* to) {\n" % s.name)
        out.append("  const auto& v = *static_cast<const %s*>(from);\n" % vendor)
        out.append("  auto& n = *static_cast<msg::%s*>(to);\n" % s.name)
        for f in s.fields:
            if f.kind == "string":
                out.append("  n.%s.assign(v.%s().c_str());\n" % (f.name, f.name))
            elif f.kind == "enum":
                out.append("  n.%s = static_cast<msg::%s>(v.%s());\n" % (f.name, f.cpp_type, f.name))
            else:
                out.append("  n.%s = v.%s();\n" % (f.name, f.name))
        out.append("}\n\n")
    out.append("}  // namespace\n\n")
    for s in structs:
        vendor = "::%s::%s" % (module, s.name)
        out.append("extern const FastddsTypeHooks fastdds_hooks_%s{\n" % s.name)
        out.append("    [] { return eprosima::fastdds::dds::TypeSupport(new %sPubSubType()); },\n" % vendor)
        out.append("    [] { return static_cast<void*>(new %s()); },\n" % vendor)
        out.append("    [](void* sample) { delete static_cast<%s*>(sample); },\n" % vendor)
        out.append("    &%s_to_vendor, &%s_from_vendor};\n\n" % (s.name, s.name))
    out.append("}  // namespace %s::bus::detail\n" % module)
    return "".join(out)


def cyclonedds_source(module, structs, idl_name, idl_stem):
    out = [HEADER_BANNER % idl_name,
           "#include <cstddef>\n\n",
           '#include "%s.h"\n' % idl_stem,
           '#include "windpitch/msg/windpitch.hpp"\n#include "cyclonedds/type_hooks.hpp"\n\n',
           "// Cyclone reads and writes the neutral struct in place, so it must have the\n"
           "// memory layout of the struct idlc generated: checked here, field by field.\n",
           "namespace %s::bus::detail {\n\n" % module]
    for s in structs:
        c = "%s_%s" % (module, s.name)
        n = "msg::%s" % s.name
        out.append("static_assert(sizeof(%s) == sizeof(%s), \"%s: size differs from idlc's\");\n" % (n, c, s.name))
        out.append("static_assert(alignof(%s) == alignof(%s), \"%s: alignment differs\");\n" % (n, c, s.name))
        for f in s.fields:
            out.append("static_assert(offsetof(%s, %s) == offsetof(%s, %s) && sizeof(%s::%s) == sizeof(%s::%s),\n"
                       "              \"%s.%s: layout differs from idlc's\");\n"
                       % (n, f.name, c, f.name, n, f.name, c, f.name, s.name, f.name))
        out.append("extern const CycloneddsTypeHooks cyclonedds_hooks_%s{&%s_desc};\n\n" % (s.name, c))
    out.append("}  // namespace %s::bus::detail\n" % module)
    return "".join(out)


def write_if_changed(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("idl")
    parser.add_argument("--out", required=True, help="output directory")
    args = parser.parse_args()
    try:
        module, enums, structs = parse(args.idl)
    except (IdlError, OSError) as e:
        sys.exit("windpitch_idlgen: error: %s" % e)
    idl_name = os.path.basename(args.idl)
    stem = os.path.splitext(idl_name)[0]
    write_if_changed(os.path.join(args.out, "include", module, "msg", stem + ".hpp"),
                     neutral_header(module, enums, structs, idl_name))
    write_if_changed(os.path.join(args.out, "src", "topics.cpp"), topics_source(module, structs, idl_name))
    write_if_changed(os.path.join(args.out, "src", "fastdds_hooks.cpp"),
                     fastdds_source(module, structs, idl_name, stem))
    write_if_changed(os.path.join(args.out, "src", "cyclonedds_hooks.cpp"),
                     cyclonedds_source(module, structs, idl_name, stem))


if __name__ == "__main__":
    main()
