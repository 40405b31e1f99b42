"""Episodes with one of our robots within 0.5 m of the ball for >= 3 s of play: how many end with
our kick, how many with the opponents' touch first (the ball taken off us while we walk round it)."""
import gzip, json, sys, math, collections
team = sys.argv[1]; out = collections.Counter()
for path in sys.argv[2:]:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    idx = [tuple(r) for r in h['robots']]; ours = [i for i, r in enumerate(idx) if r[0] == side]
    frames = [l for l in lines if l['type'] == 'frame']
    ev = [l for l in lines if l['type'] == 'event' and l['kind'] in ('kick', 'touch') and l.get('detail') != 'miss']
    start = None
    for f in frames:
        b = f['ball']
        near = f['phase'] == 'playing' and min(math.hypot(f['robots'][i][0]-b[0], f['robots'][i][1]-b[1]) for i in ours) <= 0.5
        if near and start is None: start = f['t']
        if not near and start is not None:
            if f['t'] - start >= 3.0:
                first = next((e for e in ev if e['t'] >= start + 1.0), None)
                a = 1 if (side == 'home') == (f['half'] == 1) else -1
                third = 'own' if b[0]*a < -1 else ('mid' if b[0]*a < 1 else 'att')
                out[third, 'ours' if first and first.get('side') == side else 'theirs'] += 1
            start = None
print(team, '  '.join(f"{t}: ours {out[t,'ours']} theirs {out[t,'theirs']}" for t in ('own','mid','att')))
