"""Every example of the served OpenAPI document, sent to the real server (issue 26).

    python scripts/run_examples.py http://127.0.0.1:PORT

Each route with a request body must carry at least one example (in its request
schema); each example is sent as its media type says (JSON, or multipart with the
frame table as a CSV file part) and must be answered 200 with a body that validates
against the route's 200 response schema. Prints one line per example; exits non-zero
naming every failure.
"""

import sys
import time

import httpx
import jsonschema

TIMEOUT_S = 60


def resolve(spec, node):
    """The schema a `$ref` points at, followed until it is no reference."""
    while isinstance(node, dict) and "$ref" in node:
        target = spec
        for part in node["$ref"][2:].split("/"):
            target = target[part.replace("~1", "/").replace("~0", "~")]
        node = target
    return node


def validate(spec, schema, value):
    """Errors of `value` against a schema of the document, $refs resolved in it."""
    wrapped = {"$schema": "https://json-schema.org/draft/2020-12/schema", "components": spec["components"], **schema}
    v = jsonschema.Draft202012Validator(wrapped)
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message[:200]}" for e in v.iter_errors(value)]


def send(client, base, path, mime, example):
    if mime == "application/json":
        return client.post(base + path, json=example, headers={"accept": "application/json"})
    data = {k: str(v) for k, v in example.items() if k != "frame_table"}
    files = {"frame_table": ("table.csv", example["frame_table"].encode(), "text/csv")}
    return client.post(base + path, data=data, files=files, headers={"accept": "application/json"})


def main(base):
    client = httpx.Client(timeout=TIMEOUT_S)
    spec = client.get(base + "/openapi.json").json()
    failures, count = [], 0
    for path, ops in spec["paths"].items():
        for method, op in ops.items():
            if "requestBody" not in op:
                continue
            sent = 0
            for mime, media in op["requestBody"]["content"].items():
                schema = resolve(spec, media["schema"])
                for example in schema.get("examples", []):
                    sent += 1
                    count += 1
                    errors = validate(spec, media["schema"], example)
                    if errors:
                        failures.append(f"{path} ({mime}): the example breaks its own schema: {errors}")
                        continue
                    t0 = time.monotonic()
                    r = send(client, base, path, mime, example)
                    took = time.monotonic() - t0
                    ok = r.status_code == 200
                    if ok:
                        ok_media = op["responses"]["200"]["content"]
                        ct = r.headers.get("content-type", "").split(";")[0]
                        if ct not in ok_media:
                            failures.append(f"{path} ({mime}): answered {ct}, not a documented type")
                        elif ct == "application/json":
                            errors = validate(spec, ok_media[ct]["schema"], r.json())
                            if errors:
                                failures.append(f"{path} ({mime}): the response breaks its schema: {errors[:5]}")
                    else:
                        failures.append(f"{path} ({mime}): {r.status_code} {r.text[:300]}")
                    print(f"  {method.upper()} {path} ({mime}): {r.status_code} in {took:.2f} s")
            if sent == 0:
                failures.append(f"{method.upper()} {path}: its request schema carries no example")
    for f in failures:
        print("FAIL", f)
    if failures:
        sys.exit(f"{len(failures)} of the document's examples failed")
    print(f"{count} examples of the document answered 200 and match the response schemas")


if __name__ == "__main__":
    main(sys.argv[1].rstrip("/"))
