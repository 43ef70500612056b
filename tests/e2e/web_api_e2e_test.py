#!/usr/bin/env python3
"""The web report's JSON API (issue: the web report).

Every endpoint's JSON shape against a daemon with a finished case, 404 for
unknown ids and paths, 400 for bad filters, 405 for writes, and with
tokens on: 401 without or with a wrong token, 200 with any role (every
role may read, so no read is ever 403), static pages served without one.

    web_api_e2e_test.py DYNDERIVD SCRATCH
"""
import json
import shutil
import sys
import urllib.error
import urllib.request

from daemon_harness import Daemon, check, fail, tiny_case

DAEMON, SCRATCH = sys.argv[1], sys.argv[2] + "/web_api_e2e"
READ = "web-reader-token-0123456789"


def get(base, path, token=None, method="GET"):
    request = urllib.request.Request(base + path, method=method)
    if token:
        request.add_header("Authorization", "Bearer " + token)
    try:
        with urllib.request.urlopen(request, timeout=30) as r:
            return r.status, r.headers.get("Content-Type"), r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("Content-Type"), e.read()


def api(base, path, token=None, expect=200):
    status, kind, body = get(base, path, token)
    check(status == expect, f"GET {path}: {status}, expected {expect}: {body[:300]}")
    check(kind == "application/json", f"GET {path}: Content-Type {kind}")
    doc = json.loads(body)
    if expect != 200:
        check(isinstance(doc.get("error"), str) and doc["error"],
              f"GET {path}: {status} without an error message")
    return doc


def http_base(d):
    for line in d.log:
        if "web report on http://" in line:
            return "http://" + line.split("web report on http://")[1].split("/")[0]
    fail("the daemon did not report its web address")


def main():
    shutil.rmtree(SCRATCH, ignore_errors=True)
    tokens = {"ci": (READ, "read"), "ops": ("web-admin-token-0123456789", "admin")}
    d = Daemon(DAEMON, SCRATCH, tokens=tokens,
               extra={"http": "127.0.0.1:0"}).start()
    base = http_base(d)
    c = d.client(tokens["ops"][0])
    cid = c.submit(tiny_case(name="web api case")).id
    c.wait(cid, timeout=120)

    # Tokens: 401 without or with a wrong one; any role reads.
    api(base, "/api/cases", expect=401)
    api(base, "/api/cases", token="wrong-token-0123456789", expect=401)
    status, _, _ = get(base, "/api/cases")
    check(status == 401, "401 expected")
    for token in (READ, tokens["ops"][0]):
        api(base, "/api/cases", token=token)
    status, kind, body = get(base, "/index.html")
    check(status == 200 and kind.startswith("text/html") and b"dynderiv" in body,
          f"the static page needs no token: {status} {kind}")
    status, kind, _ = get(base, "/vendor/chart.js")
    check(status == 200 and "javascript" in kind, f"Chart.js: {status} {kind}")

    # Shapes.
    cases = api(base, "/api/cases", READ)
    check(set(cases) >= {"cases", "next_page_token"}, f"/api/cases keys {set(cases)}")
    row = cases["cases"][0]
    for key in ("id", "spec", "spec_hash", "state", "priority", "tags",
                "submit_time", "progress", "owner", "headline"):
        check(key in row, f"/api/cases row lacks {key}")
    check(row["headline"]["name"] == "Cm_q_plus_alphadot"
          and row["headline"]["value"] < 0, f"headline {row['headline']}")
    one = api(base, f"/api/cases/{cid}", READ)
    check(one["id"] == cid and one["state"] == "SUCCEEDED"
          and one["spec"]["flow"]["mach"] == 2, "/api/cases/{id}")
    h = api(base, f"/api/cases/{cid}/history?channels=t,Cm&stride=32", READ)
    check(h["steps"] == [0, 32, 64, 96, 128] and set(h["channels"]) == {"t", "Cm"}
          and len(h["channels"]["Cm"]) == 5 and h["truncated"] is False,
          f"history {h}")
    full = api(base, f"/api/cases/{cid}/history", READ)
    check(len(full["steps"]) == 129 and "alpha_deg" in full["channels"],
          "the full history")
    res = api(base, f"/api/cases/{cid}/residuals", READ)
    check(len(res["iterations"]) == len(res["residuals"]) > 1
          and res["iterations"][:2] == [1, 2] and res["truncated"] is False
          and res["residuals"][-1] < res["residuals"][0],
          f"the initial flow's steady convergence {str(res)[:200]}")
    dv = api(base, f"/api/cases/{cid}/derivatives", READ)
    check(set(dv) >= {"derivatives", "frequency", "cycles_used", "warnings"},
          f"derivatives keys {set(dv)}")
    d0 = dv["derivatives"][0]
    for key in ("name", "method", "value", "std_error", "normalization",
                "reference_length", "reference_area", "moment_center",
                "provenance"):
        check(key in d0, f"derivative lacks {key}")
    dv2 = api(base, f"/api/cases/{cid}/derivatives?normalization=L_OVER_2V", READ)
    pick = lambda doc, n: next(x["value"] for x in doc["derivatives"]
                               if x["name"] == n and x["method"] == "integral")
    check(abs(pick(dv2, "Cm_q_plus_alphadot") - 2 * pick(dv, "Cm_q_plus_alphadot"))
          < 1e-12 and pick(dv2, "Cm_alpha") == pick(dv, "Cm_alpha"),
          "L_OVER_2V doubles rates only")
    q = api(base, "/api/derivatives?family=SECTION&mach_min=1.9&mach_max=2.1"
            "&name=Cm_q_plus_alphadot&method=integral"
            "&param.section.thickness_ratio_min=0.02", READ)
    check(len(q["rows"]) == 1 and q["rows"][0]["cg_x_fraction"] == 0.35
          and q["rows"][0]["derivative"]["provenance"]["case_id"] == cid,
          f"/api/derivatives rows {q}")
    check(not api(base, "/api/derivatives?family=SECTION&mach_min=3", READ)["rows"],
          "a Mach >= 3 query found the case")
    # The flow model: each row says it, and it filters (the case is Euler).
    check(q["rows"][0]["flow_model"] == "EULER", f"flow_model of {q['rows'][0]}")
    check(api(base, "/api/derivatives?family=SECTION&model=EULER", READ)["rows"]
          and not api(base, "/api/derivatives?family=SECTION&model=RANS_SA"
                      "&model=LAMINAR", READ)["rows"],
          "the model filter")
    # Spalart's compressibility correction: each row says it (an Euler case
    # is without), and it filters.
    check(q["rows"][0]["sa_compressibility_correction"] is False,
          f"sa_compressibility_correction of {q['rows'][0]}")
    check(api(base, "/api/derivatives?family=SECTION&sa_comp=false", READ)["rows"]
          and not api(base, "/api/derivatives?family=SECTION&sa_comp=true",
                      READ)["rows"],
          "the sa_comp filter")

    # Errors.
    for path in ("/api/cases/c-999999", "/api/cases/xyz",
                 "/api/cases/c-999999/history", "/api/cases/c-999999/derivatives",
                 "/api/cases/c-999999/residuals",
                 "/api/nothing"):
        api(base, path, READ, expect=404)
    for path, words in (
            ("/api/derivatives?mach_min=abc", "mach_min"),
            ("/api/derivatives?family=FOO", "family"),
            ("/api/derivatives?machmin=2", "machmin"),
            ("/api/derivatives?mach_min=3&mach_max=2", "mach.min"),
            ("/api/derivatives?page_size=20000", "page_size"),
            ("/api/derivatives?normalization=X", "normalization"),
            ("/api/derivatives?model=K_OMEGA", "model"),
            ("/api/derivatives?sa_comp=yes", "sa_comp"),
            ("/api/cases?state=DONE", "state"),
            ("/api/cases?page_size=-1", "page_size"),
            (f"/api/cases/{cid}/history?channels=nope", "nope"),
            (f"/api/cases/{cid}/history?stride=x", "stride")):
        doc = api(base, path, READ, expect=400)
        check(words in doc["error"], f"{path}: error {doc['error']!r} lacks {words!r}")
    # Bad parameters as data, the same violations gRPC's BadRequest names.
    doc = api(base, "/api/derivatives?mach_min=abc", READ, expect=400)
    check([v["field"] for v in doc.get("violations", [])] == ["mach_min"],
          f"violations of a bad parameter: {doc}")
    status, _, _ = get(base, "/api/cases", READ, method="POST")
    check(status == 405, f"POST /api/cases: {status}")
    status, _, _ = get(base, "/api/cases", READ, method="DELETE")
    check(status == 405, f"DELETE /api/cases: {status}")
    check(d.terminate() == 0, "SIGTERM")
    print("web api e2e: OK")


if __name__ == "__main__":
    main()
