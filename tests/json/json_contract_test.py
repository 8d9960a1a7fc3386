#!/usr/bin/python3
"""The JSON contract (docs/JSON.md, docs/schema/): every command and kind with --json prints exactly one
JSON document on stdout (tables and notes go to stderr), stamped with its schema and schema_version, and
valid against its schema in docs/schema/; `run` writes the same document to DIR/summary.json.

argv: mmcsim, the source directory.  Uses Debian's python3-jsonschema."""
import json, os, subprocess, sys, tempfile

import jsonschema

exe, src = sys.argv[1], sys.argv[2]
failures = []
checks = 0


def check(cond, what):
    global checks
    checks += 1
    if not cond:
        failures.append(what)
        print("FAILED:", what, file=sys.stderr)


_validators = {}


def schema(name):
    """The validator of docs/schema/NAME.schema.json, read and checked once."""
    if name not in _validators:
        with open(os.path.join(src, "docs", "schema", name + ".schema.json")) as f:
            s = json.load(f)
        jsonschema.Draft202012Validator.check_schema(s)  # the schema itself is well formed
        _validators[name] = jsonschema.Draft202012Validator(s)
    return _validators[name]


def one(args, name, out=None):
    """Run mmcsim ARGS; stdout must be one document valid against schema NAME."""
    p = subprocess.run([exe] + args, capture_output=True, text=True, cwd=src)
    what = "mmcsim " + " ".join(args)
    check(p.returncode == 0, "%s: exit %d: %s" % (what, p.returncode, p.stderr[-400:]))
    try:
        doc = json.loads(p.stdout)  # the whole of stdout: any table or note there fails here
    except ValueError as e:
        check(False, "%s: stdout is not one JSON document (%s): %r" % (what, e, p.stdout[:200]))
        return None
    check(doc.get("schema") == "mmcsim." + name and doc.get("schema_version") == schema(name).schema["properties"]["schema_version"]["const"], what + ": schema stamp")
    errs = sorted(schema(name).iter_errors(doc), key=lambda e: list(e.path))
    for e in errs[:5]:
        check(False, "%s: %s at %s" % (what, e.message, "/".join(map(str, e.path))))
    check(not errs, what + ": valid against docs/schema/%s.schema.json" % name)
    if out:
        with open(os.path.join(out, "summary.json")) as f:
            check(json.load(f) == doc, what + ": summary.json is the document printed")
    return doc


with tempfile.TemporaryDirectory(prefix="mmc_json_") as tmp:
    one(["analyze", "--json"], "analyze")
    one(["analyze", "--gimbal", "--json"], "analyze")
    g = one(["analyze", "--gazebo", "--json"], "analyze")
    check(g is not None and [x["name"] for x in g.get("presets", {}).get("sets", [])] == ["table1", "gazebo", "gazebo_t1gains"],
          "analyze --gazebo --json: the presets block, three sets")
    one(["check-model", "models/mmc_quad.xml", "--json"], "check-model")
    one(["check-model", "models/mmc_gimbal.xml", "--json"], "check-model")
    one(["bench", "tests/data/short_step.yaml", "--repeat", "1", "--no-sweep", "--no-commands", "--json"], "bench")
    # every kind of `mmcsim run`, on its shortest scenario
    kinds = {}
    for f in ["tests/data/short_step.yaml", "tests/data/gimbal_static.yaml", "tests/data/gimbal_freq.yaml",
              "tests/data/exp_linearize.yaml", "scenarios/gain_ramp.yaml", "scenarios/critical_gain.yaml",
              "scenarios/rate_steps_zm.yaml", "scenarios/identify_inertia.yaml", "scenarios/identify_servo.yaml",
              "tests/data/convergence_quick.yaml"]:
        out = os.path.join(tmp, os.path.basename(f))
        doc = one(["run", f, "--json", "--out", out], "run", out)
        if doc:
            kinds[doc.get("kind")] = f
    every = schema("run").schema["properties"]["kind"]["enum"]
    check(sorted(kinds) == sorted(every), "every kind run: %s of %s" % (sorted(kinds), sorted(every)))
    # a sweep's summary.json
    out = os.path.join(tmp, "sweep")
    p = subprocess.run([exe, "sweep", "tests/data/valgrind_sweep.yaml", "--quiet", "--out", out], capture_output=True,
                       text=True, cwd=src)
    check(p.returncode == 0, "sweep: exit %d: %s" % (p.returncode, p.stderr[-400:]))
    if p.returncode == 0:
        with open(os.path.join(out, "summary.json")) as f:
            doc = json.load(f)
        errs = list(schema("sweep").iter_errors(doc))
        for e in errs[:5]:
            check(False, "sweep summary: %s at %s" % (e.message, "/".join(map(str, e.path))))
        check(not errs and doc.get("schema") == "mmcsim.sweep", "sweep summary.json valid")

print("%s: %d checks, %d failed" % (os.path.basename(__file__), checks, len(failures)))
sys.exit(1 if failures or checks == 0 else 0)
