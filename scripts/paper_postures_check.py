#!/usr/bin/env python3
"""`quadgrasp plan --postures paper` against the postures of round 1 (the golden results as first
recorded, commit 6822254, read from git): demo model and soup can, every posture's kind,
surfaces, rejection, width and TCP pose to 1e-9 relative.
   /usr/bin/python3 scripts/paper_postures_check.py [BUILD_DIR]   (from the repository root)"""
import json, subprocess, sys
ROUND1 = '6822254'
build = sys.argv[1] if len(sys.argv) > 1 else 'build'
g = json.loads(subprocess.run(['git', 'show', ROUND1 + ':tests/data/golden/results.json'],
                              capture_output=True, text=True, check=True).stdout)
paths = {'demo': 'data/models/demo_bottle.stl', 'soup_can': 'tests/data/ycb/005_tomato_soup_can.stl'}
def close(a, b, tol=1e-9):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return abs(a - b) <= tol * max(1.0, abs(a), abs(b))
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    return a == b
for name, path in paths.items():
    seg_old = g[name]['segment']
    out = subprocess.run([build + '/quadgrasp', 'plan', path, '--unit', 'm', '--postures', 'paper', '--all-postures', '-o', '-'], capture_output=True, text=True)
    new = json.loads(out.stdout)
    old = g[name]['plan']
    so = seg_old.get('surfaces', [])
    sn = new['surfaces']
    same_surf = len(so) == len(sn) and all(a.get('type') == b.get('type') for a, b in zip(so, sn))
    og = old['grasps']; ng = new['grasps']
    def sig(p, new):
        pos = p['tcp']['position'] if new else p['tcp_position']
        q = p['tcp']['quat_wxyz'] if new else p['tcp_quat_wxyz']
        return (p['kind'], tuple(p['surfaces']), p.get('rejection'), p['width'], tuple(pos), tuple(q))
    old_sigs = sorted([sig(p, False) for p in og], key=lambda t: (t[0], t[1], t[4], t[5]))
    new_sigs = sorted([sig(p, True) for p in ng], key=lambda t: (t[0], t[1], t[4], t[5]))
    match = len(old_sigs) == len(new_sigs) and all(a[0] == b[0] and a[1] == b[1] and a[2] == b[2] and close(a[3], b[3]) and close(list(a[4]), list(b[4])) and close(list(a[5]), list(b[5])) for a, b in zip(old_sigs, new_sigs))
    print(name, 'surfaces', len(so), len(sn), 'types same' if same_surf else 'types differ', '| postures', len(og), len(ng), 'identical (kind, surfaces, rejection, width, tcp to 1e-9)' if match else 'DIFFER')
    if not match:
        for a, b in list(zip(old_sigs, new_sigs))[:3]: print(' old', a, '\n new', b)
    failed = not match or not same_surf
    if failed: sys.exit(1)
