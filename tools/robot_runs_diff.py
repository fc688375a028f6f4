#!/usr/bin/env python3
"""Compare every scene's robot_runs.json of two set copies, timing fields stripped.

usage: tools/robot_runs_diff.py SET_A SET_B [--text]  (prints per run the top-level fields that differ;
IK failure reasons, the restarts' best errors or the shape bound's words, are compared as one
token unless --text)
"""
import json, os, sys, re

TIMING = re.compile(r'(^|_)(wall|cpu)(_|$)|planning_s$|_ms$|choice_s$|elapsed')

IKFAIL = re.compile(r"IK: no joint configuration within limits reaches the palm target\(s\)"
                    r"(?: after \d+ attempts; best remaining error(?: (?:left|right) [-0-9.e+]+ mm / [-0-9.e+]+ deg)+"
                    r"|; outside the arm's range: .*? allow\))")
NORMALIZE = '--text' not in sys.argv

def strip(x):
    if isinstance(x, str) and NORMALIZE:
        return IKFAIL.sub('IK-FAIL', x)
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not TIMING.search(k)}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x

def runs(path):
    with open(path) as f:
        j = json.load(f)
    return j, strip(j.get('runs', {}))

args = [x for x in sys.argv[1:] if not x.startswith('--')]
a, b = args[0], args[1]
scenes = sorted(os.listdir(os.path.join(a, 'scenes')))
n_runs = n_same = n_text_only = 0
diffs = []
for s in scenes:
    pa = os.path.join(a, 'scenes', s, 'robot_runs.json')
    pb = os.path.join(b, 'scenes', s, 'robot_runs.json')
    if not (os.path.exists(pa) and os.path.exists(pb)):
        if os.path.exists(pa) != os.path.exists(pb):
            diffs.append((s, '*', 'robot_runs.json missing on one side'))
        continue
    ja, ra = runs(pa)
    jb, rb = runs(pb)
    for k in sorted(set(ra) | set(rb)):
        n_runs += 1
        if k not in ra or k not in rb:
            diffs.append((s, k, 'run missing on one side'))
            continue
        if ra[k] == rb[k]:
            n_same += 1
            continue
        fields = sorted(f for f in set(ra[k]) | set(rb[k]) if ra[k].get(f) != rb[k].get(f))
        if fields == ['plan_attempts']:
            n_text_only += 1
        diffs.append((s, k, ','.join(fields)))
    # The header without the build's commit (differs between builds by construction).
    oa = {k: v for k, v in strip(ja).items() if k not in ('runs', 'commit')}
    ob = {k: v for k, v in strip(jb).items() if k not in ('runs', 'commit')}
    if oa != ob:
        diffs.append((s, '(header)', ','.join(sorted(f for f in set(oa) | set(ob) if oa.get(f) != ob.get(f)))))
print(f'{n_runs} runs, {n_same} equal, {n_text_only} differ only in plan_attempts, '
      f'{len(diffs) - n_text_only} other differences')
for d in diffs:
    print('  ', *d)
