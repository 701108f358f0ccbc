#!/usr/bin/env python3
"""Checks JSON documents against a JSON Schema (draft-07), as the tests check every
`kinegen calibrate --json` against docs/schema/calibration-result.schema.json:

    tools/check-json-schema.py SCHEMA FILE...     (FILE "-": standard input)

Exit 0 when every document validates, 1 when one does not (each problem printed with
its path in the document), 2 when the schema or a document cannot be read or
python3-jsonschema is not installed (Debian: apt-get install python3-jsonschema)."""
import json
import sys


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import jsonschema
    except ImportError:
        print("check-json-schema: python3-jsonschema is not installed (apt-get install python3-jsonschema)", file=sys.stderr)
        return 2
    try:
        with open(argv[1], encoding="utf-8") as f:
            schema = json.load(f)
        jsonschema.Draft7Validator.check_schema(schema)
    except (OSError, ValueError, jsonschema.exceptions.SchemaError) as e:
        print(f"check-json-schema: {argv[1]}: not a readable draft-07 schema: {e}", file=sys.stderr)
        return 2
    validator = jsonschema.Draft7Validator(schema)
    failed = False
    for name in argv[2:]:
        try:
            document = json.load(sys.stdin) if name == "-" else json.load(open(name, encoding="utf-8"))
        except (OSError, ValueError) as e:
            print(f"check-json-schema: {name}: not readable JSON: {e}", file=sys.stderr)
            return 2
        for error in sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path)):
            where = "/".join(str(p) for p in error.absolute_path) or "(the document)"
            print(f"{name}: {where}: {error.message}")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
