"""The README's C++ blocks compile and run: each ```cpp block becomes the body of a main()."""
import pathlib
import re
import subprocess
import sys

root, work, cxx = map(pathlib.Path, sys.argv[1:4])
blocks = re.findall(r"```cpp\n(.*?)```", (root / "README.md").read_text(), re.S)
if len(blocks) < 2:
    sys.exit(f"expected the README's C++ blocks, found {len(blocks)}")
prelude = ("#include <threepoint/threepoint.hpp>\n#include <array>\n#include <vector>\n"
           "using namespace threepoint;\ntemplate <class P> void draw(const P&) {}\n")
for i, body in enumerate(blocks):
    body = body.replace("#include <threepoint/threepoint.hpp>\n", "").replace("using namespace threepoint;\n", "")
    src = work / f"readme_snippet{i}.cpp"
    src.write_text(prelude + "int main() {\n  const double now = 0.1;\n" + body + "  return 0;\n}\n")
    exe = work / f"readme_snippet{i}"
    cc = subprocess.run([str(cxx), "-std=c++17", "-Wall", "-Werror", "-Wno-unused-variable", "-Wno-unused-but-set-variable", f"-I{root}/include",
                         str(src), "-o", str(exe)], capture_output=True, text=True)
    if cc.returncode:
        sys.exit(f"README C++ block {i} does not compile:\n{cc.stderr}")
    if subprocess.run([str(exe)]).returncode:
        sys.exit(f"README C++ block {i} fails when run")
print(f"{len(blocks)} README C++ blocks compile and run")
