#!/usr/bin/env bash
# The README's C++ examples are the demos they name: each ```cpp block that starts with an
# #include must equal, byte for byte, the code of demos/plan_perlin.cpp or demos/ompl_jps_2d.cpp
# from its first #include on (the demos are built and run by the suite; the README is not).
# Usage: check_readme_examples.sh REPOSITORY_ROOT
set -euo pipefail
root="$1"
/usr/bin/python3 - "$root" <<'PY'
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
readme = (root / "README.md").read_text()
blocks = [b for b in re.findall(r"```cpp\n(.*?)```", readme, re.S) if b.startswith("#include")]
demos = {}
for name in ("demos/plan_perlin.cpp", "demos/ompl_jps_2d.cpp"):
    code = (root / name).read_text()
    demos[name] = code[code.index("#include"):]
missing = [name for name, code in demos.items() if code not in blocks]
if missing or len(blocks) != len(demos):
    print(f"README.md: {len(blocks)} C++ examples; not the code of: {', '.join(missing) or '-'}", file=sys.stderr)
    sys.exit(1)
print(f"README.md: {len(blocks)} C++ examples match their demos")
PY
