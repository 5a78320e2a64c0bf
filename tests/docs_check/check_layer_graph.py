"""ARCHITECTURE.md's arrows between the engine's layers, and between
reanalysis's, are the build's.

Each layer's row in ARCHITECTURE.md's folder table names what it depends
on; its CMakeLists.txt links exactly those grainlog libraries (PUBLIC), and
nothing else of ours. Exits 1 naming the layer that differs.
"""
import pathlib
import re
import sys

# wing, its layers, the prefix of its layers' library names
WINGS = (("engine", ("runtime", "physics", "protocols", "packings", "log_bridge"), "grainlog_"),
         ("reanalysis", ("common", "fields", "timeline", "reductions", "ensembles", "export"), "grainlog_reanalysis_"))


def linked(root, wing, layer, prefix):
    """The grainlog libraries `layer` links PUBLIC, by their layer names
    (a library of another wing, log_format, by its own)."""
    text = (root / wing / layer / "CMakeLists.txt").read_text()
    match = re.search(r"target_link_libraries\(%s%s\s+PUBLIC([^)]*?)(?:PRIVATE[^)]*)?\)" % (prefix, layer), text)
    if not match:
        return set()
    names = set()
    for name in match.group(1).split():
        if name.startswith(prefix):
            names.add(name[len(prefix):])
        elif name.startswith("grainlog_"):
            names.add(name[len("grainlog_"):])
    return names


def documented(root, wing, layer):
    for line in (root / "ARCHITECTURE.md").read_text().splitlines():
        if line.startswith("| `%s/%s/`" % (wing, layer)):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            return {name.strip() for name in cells[-1].split(",") if name.strip()}
    raise SystemExit("ARCHITECTURE.md: no row for %s/%s/" % (wing, layer))


def main():
    root = pathlib.Path(sys.argv[1])
    wrong = 0
    for wing, layers, prefix in WINGS:
        for layer in layers:
            built, said = linked(root, wing, layer, prefix), documented(root, wing, layer)
            if built != said:
                print("%s/%s: ARCHITECTURE.md says %s, the build links %s" % (wing, layer, sorted(said), sorted(built)))
                wrong += 1
            else:
                print("%s/%s -> %s" % (wing, layer, ", ".join(sorted(built))))
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
