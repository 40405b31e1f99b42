import gzip, json, sys, math, bisect
path, team, t0, t1 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
lines = [json.loads(l) for l in gzip.open(path, 'rt')]
h = lines[0]; side = 'home' if h['home'] == team else 'away'
idx = [tuple(r) for r in h['robots']]
f = None
for l in lines:
    if l['type'] == 'frame': f = l; continue
    if l['type'] == 'decisions' and t0 <= l['t'] <= t1 and f:
        for d in l['robots']:
            if d['robot'][0] == side and d['role'] == 'K':
                r = f['robots'][idx.index(tuple(d['robot']))]; b = f['ball']
                k = d.get('kick')
                print(f"{l['t']:.1f} K{d['robot'][1]} r ({r[0]:+.2f},{r[1]:+.2f},{math.degrees(r[2]):+4.0f}) ball ({b[0]:+.2f},{b[1]:+.2f}) cmd {[round(c,2) if c is not None else None for c in d['cmd']]} kick {[round(c,2) for c in k] if k else None} mode {d.get('mode')}")
