"""Per goal conceded: the 10 s before, every 2 s: ball (our frame), our kicker's distance to the ball and its chosen kick angle, nearest opponent's distance."""
import gzip, json, sys, math, bisect
team = sys.argv[1]
for path in sys.argv[2:]:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    idx = [tuple(r) for r in h['robots']]
    frames = [l for l in lines if l['type'] == 'frame']; ft = [f['t'] for f in frames]
    decs = [l for l in lines if l['type'] == 'decisions']; dt = [d['t'] for d in decs]
    ev = [l for l in lines if l['type'] == 'event']
    for g in ev:
        if g['kind'] != 'goal' or g.get('side') == side: continue
        last_ours = max([e['t'] for e in ev if e['kind'] in ('kick','touch') and e.get('side') == side and e['t'] < g['t']] or [0])
        print(f"{path.split('/')[-1][:40]} goal at {g['t']:.0f}, our last touch {g['t']-last_ours:.0f} s before")
        for s in (10, 8, 6, 4, 2):
            t = g['t'] - s
            f = frames[bisect.bisect_left(ft, t)]
            if f['phase'] != 'playing': continue
            a = 1 if (side == 'home') == (f['half'] == 1) else -1
            b = f['ball']
            d = decs[min(bisect.bisect_left(dt, t), len(decs)-1)]
            k = [x for x in d['robots'] if x['robot'][0] == side and x['role'] == 'K']
            opp = min(math.hypot(r[0]-b[0], r[1]-b[1]) for (sd, n), r in zip(idx, f['robots']) if sd != side)
            if k:
                r = f['robots'][idx.index(tuple(k[0]['robot']))]
                kk = k[0].get('kick') or [b[0], b[1], float('nan')]
                ang = math.degrees(math.atan2((kk[1]-b[1])*a, (kk[0]-b[0])*a))
                face = math.degrees(math.atan2(math.sin(r[2]) * a, math.cos(r[2]) * a))
                print(f"   -{s}s ball ({b[0]*a:+.1f},{b[1]*a:+.1f}) K{k[0]['robot'][1]} d {math.hypot(r[0]-b[0], r[1]-b[1]):.2f} facing {face:+4.0f} kick {ang:+4.0f} q {kk[2]:+.2f} | opp d {opp:.2f}")
