"""ARCHITECTURE.md's arrows between the engine's layers are the build's.

Each engine layer's row in ARCHITECTURE.md's folder table names what it
depends on; its CMakeLists.txt links exactly those grainlog libraries
(PUBLIC), and nothing else of ours. Exits 1 naming the layer that differs.
"""
import pathlib
import re
import sys

LAYERS = ("runtime", "physics", "protocols", "packings", "log_bridge")


def linked(root, layer):
    text = (root / "engine" / layer / "CMakeLists.txt").read_text()
    match = re.search(r"target_link_libraries\(grainlog_%s\s+PUBLIC([^)]*)\)" % layer, text)
    if not match:
        raise SystemExit("engine/%s/CMakeLists.txt: no target_link_libraries(grainlog_%s PUBLIC ...)" % (layer, layer))
    return {name[len("grainlog_"):] for name in match.group(1).split() if name.startswith("grainlog_")}


def documented(root, layer):
    for line in (root / "ARCHITECTURE.md").read_text().splitlines():
        if line.startswith("| `engine/%s/`" % layer):
            cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
            return {name.strip() for name in cells[-1].split(",") if name.strip()}
    raise SystemExit("ARCHITECTURE.md: no row for engine/%s/" % layer)


def main():
    root = pathlib.Path(sys.argv[1])
    wrong = 0
    for layer in LAYERS:
        built, said = linked(root, layer), documented(root, layer)
        if built != said:
            print("engine/%s: ARCHITECTURE.md says %s, the build links %s" % (layer, sorted(said), sorted(built)))
            wrong += 1
        else:
            print("engine/%s -> %s" % (layer, ", ".join(sorted(built))))
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
