"""The served OpenAPI document as other tools read it (issue 26).

    python scripts/check_openapi.py http://127.0.0.1:PORT

1. openapi-spec-validator accepts /openapi.yaml;
2. PyYAML (a YAML 1.1 parser, as openapi-generator's SnakeYAML) reads /openapi.yaml to
   the same data as the server's YAML 1.2 reading served at /openapi.json;
3. every free text (description, summary, title) is quoted or block style, so that no
   parser can split it into keys, and no mapping has a key twice.
Exits non-zero naming every difference.
"""

import json
import sys
import urllib.request

import yaml
from openapi_spec_validator import validate

TEXT_KEYS = {"description", "summary", "title"}


def fetch(url):
    with urllib.request.urlopen(url, timeout=30) as r:
        return r.read().decode("utf-8")


def differences(a, b, at=""):
    """JSON pointers where a (YAML 1.1) and b (YAML 1.2) differ, with both values."""
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b), key=str):
            if k not in a or k not in b:
                yield f"{at}/{k}: only in the {'1.1' if k in a else '1.2'} reading"
            else:
                yield from differences(a[k], b[k], f"{at}/{k}")
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{at}/{i}")
    elif type(a) is not type(b) and not (
        {type(a), type(b)} <= {int, float} and a == b
    ):
        yield f"{at}: YAML 1.1 reads {a!r}, YAML 1.2 reads {b!r}"
    elif a != b:
        yield f"{at}: YAML 1.1 reads {a!r}, YAML 1.2 reads {b!r}"


def plain_texts(node, at=""):
    """Free texts written as plain scalars (a ':' or ',' in them can split them), and keys
    written twice in one mapping."""
    if isinstance(node, yaml.MappingNode):
        keys = [k.value for k, _ in node.value]
        for k in sorted({k for k in keys if keys.count(k) > 1}):
            yield f"{at}/{k} (line {node.start_mark.line + 1}): the key appears twice; parsers keep different ones"
        for k, v in node.value:
            here = f"{at}/{k.value}"
            if k.value in TEXT_KEYS and isinstance(v, yaml.ScalarNode) and v.style is None:
                yield f"{here} (line {v.start_mark.line + 1}): {v.value[:60]!r} is unquoted"
            yield from plain_texts(v, here)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            yield from plain_texts(v, f"{at}/{i}")


def main(base):
    text = fetch(base + "/openapi.yaml")
    yaml11 = yaml.safe_load(text)
    yaml12 = json.loads(fetch(base + "/openapi.json"))
    validate(yaml11)
    print("openapi-spec-validator: /openapi.yaml is a valid OpenAPI 3.1 document")
    problems = list(differences(yaml11, yaml12))
    problems += list(plain_texts(yaml.compose(text)))
    for p in problems:
        print("  ", p)
    if problems:
        sys.exit(f"{len(problems)} problems in the served document")
    print("PyYAML (YAML 1.1) reads /openapi.yaml as the server's /openapi.json (YAML 1.2)")


if __name__ == "__main__":
    main(sys.argv[1].rstrip("/"))
