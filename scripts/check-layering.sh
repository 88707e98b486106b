#!/usr/bin/env bash
# Fails when an algorithm library (services/*/lib), the geometry library (services/common/geometry) or the survey
# export writers (services/mission/export) reach protobuf, gRPC, pqxx or Beast (DESIGN §3). The mission service's
# lib/ is held to a rule one step looser, because its inputs are the stored mission records, which are the generated
# protobuf messages: it may use those messages (and services/common/wire), but no gRPC, no pqxx, no Beast and none of
# the mission's own store/, grpc/ or http/ code.
#   - by include: every #include of their files, followed through the project's own headers, is matched against the
#     forbidden headers (the chain that reaches one is printed);
#   - by link: each of their CMake targets' LINK_LIBRARIES (written by cmake/Layering.cmake at configure time) must
#     name no forbidden library, and any project library it names must itself be one of the checked ones.
# Usage: scripts/check-layering.sh [build/layering/link_libraries.tsv]   (run from the checkout root; without the
# file only the includes are checked).
set -euo pipefail
cd "$(dirname "$0")/.."

exec python3 - "${1:-}" <<'PYTHON'
import os
import re
import sys
from pathlib import Path

FORBIDDEN_HEADER = re.compile(r"\.pb\.h$|^grpcpp/|^grpc/|^google/protobuf/|pqxx|^boost/beast")
FORBIDDEN_LINK = re.compile(r"vantage_proto|vantage_wire|vantage_rpc|vantage_mission|grpc|protobuf|pqxx|beast",
                            re.IGNORECASE)
# services/mission/lib: messages yes, services and transports no.
MESSAGE_LEVEL_ROOTS = {Path("services/mission/lib")}
MESSAGE_LEVEL_FORBIDDEN_HEADER = re.compile(
    r"\.grpc\.pb\.h$|^grpcpp/|^grpc/|pqxx|^boost/beast|^mission/(store|grpc|http)/|^vantage/rpc/")
MESSAGE_LEVEL_FORBIDDEN_LINK = re.compile(r"vantage_grpc|vantage_rpc|vantage_mission_(store|grpc|http)|grpc|pqxx|beast",
                                          re.IGNORECASE)
MESSAGE_LEVEL_ALLOWED_LINK = {"vantage_proto", "vantage_wire", "vantage_geometry"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.MULTILINE)
SOURCE_SUFFIXES = {".h", ".hpp", ".cc", ".cpp"}

pure_roots = [Path("services/common/geometry"), Path("services/mission/export")] + sorted(p for p in Path("services").glob("*/lib") if p.is_dir())
# Quoted includes resolve against every include folder of the project, so a chain through any project header is seen.
include_dirs = sorted(p for p in Path("services").glob("**/include") if p.is_dir()) + [Path("services")]


def resolve(name, including_file):
    for base in [including_file.parent] + include_dirs:
        candidate = base / name
        if candidate.is_file():
            return candidate
    return None


def first_forbidden(path, seen, chain, forbidden):
    """The include chain from `path` to a header `forbidden` matches, or None."""
    for _, name in INCLUDE.findall(path.read_text(errors="replace")):
        if forbidden.search(name):
            return chain + [name]
        target = resolve(name, path)
        if target is None or target in seen:
            continue
        seen.add(target)
        found = first_forbidden(target, seen, chain + [str(target)], forbidden)
        if found:
            return found
    return None


failures = []
checked_files = 0
for root in pure_roots:
    for path in sorted(root.rglob("*")):
        if path.suffix not in SOURCE_SUFFIXES:
            continue
        checked_files += 1
        forbidden = MESSAGE_LEVEL_FORBIDDEN_HEADER if root in MESSAGE_LEVEL_ROOTS else FORBIDDEN_HEADER
        chain = first_forbidden(path, {path}, [str(path)], forbidden)
        if chain:
            failures.append("include: " + " -> ".join(chain))

link_file = sys.argv[1]
checked_targets = 0
if link_file:
    rows = [(line.split("\t") + ["", ""])[:3] for line in Path(link_file).read_text().splitlines() if line.strip()]
    pure_targets = {row[0] for row in rows}
    folders_with_targets = {row[1] for row in rows}
    for root in pure_roots:
        folder = str(root.parent) if root.name == "lib" else str(root)
        if folder not in folders_with_targets:
            failures.append(f"link: {root} has no library target built from it alone, so its links go unchecked")
    for target, folder, libraries in rows:
        checked_targets += 1
        message_level = Path(folder) / "lib" in MESSAGE_LEVEL_ROOTS
        for library in filter(None, libraries.split(";")):
            if message_level:
                if MESSAGE_LEVEL_FORBIDDEN_LINK.search(library):
                    failures.append(f"link: {target} links {library}")
                elif library.startswith("vantage_") and library not in MESSAGE_LEVEL_ALLOWED_LINK:
                    failures.append(f"link: {target} links {library}, which is not a message-level library")
                continue
            if FORBIDDEN_LINK.search(library):
                failures.append(f"link: {target} links {library}")
            elif library.startswith("vantage_") and library not in pure_targets:
                failures.append(f"link: {target} links {library}, which is not a checked pure library")

if failures:
    print("layering check FAILED: services/*/lib and services/common/geometry must not reach protobuf, gRPC, pqxx "
          "or Beast (DESIGN §3)")
    for failure in failures:
        print("  " + failure)
    sys.exit(1)
print(f"layering check passed: {checked_files} files in {', '.join(map(str, pure_roots))}; "
      f"{checked_targets} library targets' links")
PYTHON
