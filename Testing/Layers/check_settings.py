#!/usr/bin/python3
"""Checks that each filter's settings have one definition: every property of
its proxy in the ParaView XML has a setter in the filter's header whose
clamp equals the XML's range (or, for an enumeration, spans exactly its
entries' values), and PrintSelf (in any of the sources given) prints it by
name.

    check_settings.py <Plugin/IsometricMorph.xml> <Proxy>=<header>,<source>[,<source>...] ...

Enumerators are looked up in every header given.
"""
import re
import sys
import xml.etree.ElementTree as ET


def constants(header):
    """The enumerators of the header's enums, by name."""
    values = {"VTK_ID_MAX": None, "VTK_DOUBLE_MAX": None, "SINGLE_PRECISION": 0, "DOUBLE_PRECISION": 1, "DEFAULT_PRECISION": 2}
    for name, value in re.findall(r"^\s*([A-Z_]+)\s*=\s*(\d+)", header, re.M):
        values[name] = int(value)
    return values


def number(text, names):
    text = text.strip().split("::")[-1]
    if text in names:
        return names[text]
    return float(text)


def check_proxy(proxy, header, sources, names, problems):
    clamps = {m[0]: (number(m[1], names), number(m[2], names)) for m in
              re.findall(r"vtkSetClampMacro\(\s*(\w+),\s*\w+,\s*(-?[\w.:+-]+),\s*(-?[\w.:+-]+)\)", header)}
    plain = set(re.findall(r"vtkSetMacro\((\w+),", header))
    strings = set(re.findall(r"vtkSetStringMacro\((\w+)\)", header))
    printed = set(re.findall(r'os << indent << "(\w+): "', sources))
    checked = 0
    for prop in proxy.iter():
        if not prop.tag.endswith("VectorProperty") or prop.get("information_only") == "1":
            continue
        name = proxy.get("name") + "." + prop.get("name")
        key = prop.get("name")
        checked += 1
        if key not in printed:
            problems.append("%s is not printed by PrintSelf" % name)
        rng = prop.find("IntRangeDomain")
        rng = rng if rng is not None else prop.find("DoubleRangeDomain")
        enum = prop.find("EnumerationDomain")
        if key in plain and prop.find("BooleanDomain") is not None:
            continue
        if key in strings and prop.tag == "StringVectorProperty":
            continue
        if key not in clamps:
            problems.append("%s has no vtkSetClampMacro in the header" % name)
            continue
        lo, hi = clamps[key]
        if enum is not None:
            values = sorted(int(e.get("value")) for e in enum.findall("Entry"))
            if values != list(range(int(lo), int(hi) + 1)):
                problems.append("%s: the XML offers %s, the header clamps to %s..%s" % (name, values, lo, hi))
        elif rng is not None:
            xlo = float(rng.get("min")) if rng.get("min") is not None else None
            xhi = float(rng.get("max")) if rng.get("max") is not None else None
            if xlo != lo or xhi != hi:
                problems.append("%s: the XML's range is %s..%s, the header's clamp %s..%s" % (name, xlo, xhi, lo, hi))
        else:
            problems.append("%s: the header clamps it but the XML gives no range" % name)
    return checked


def main(xml_path, *filters):
    classes = {}
    for spec in filters:
        proxy, files = spec.split("=", 1)
        files = files.split(",")
        classes[proxy] = (open(files[0]).read(), "".join(open(f).read() for f in files[1:]))
    names = {}
    for header, _ in classes.values():
        names.update(constants(header))
    problems, checked = [], 0
    root = ET.parse(xml_path).getroot()
    # A proxy's properties include its base proxy's (base_proxyname); base
    # proxies of internal groups are checked through the proxies built on them.
    every = {p.get("name"): p for p in root.iter("SourceProxy")}
    internal = {p.get("name") for g in root.iter("ProxyGroup") if g.get("name").startswith("internal")
                for p in g.iter("SourceProxy")}
    proxies = {}
    for name, p in every.items():
        if name in internal:
            continue
        merged = ET.Element("SourceProxy", {"name": name})
        base = p.get("base_proxyname")
        if base:
            merged.extend(list(every[base]))
        merged.extend(list(p))
        proxies[name] = merged
    for name in sorted(set(proxies) | set(classes)):
        if name not in classes:
            problems.append("proxy %s: no header given to check it against" % name)
        elif name not in proxies:
            problems.append("proxy %s is not in the XML" % name)
        else:
            checked += check_proxy(proxies[name], classes[name][0], classes[name][1], names, problems)
    for p in problems:
        print("setting problem:", p)
    print("settings: %d properties checked, %d problems" % (checked, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
