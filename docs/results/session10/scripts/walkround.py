"""Per kick of ours: seconds its kicker spent within 0.5 m of the ball before kicking (walking round it)."""
import gzip, json, sys, math, statistics
team = sys.argv[1]; files = sys.argv[2:]
out = {'own': [], 'mid': [], 'att': []}
for path in files:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    idx = [tuple(r) for r in h['robots']]
    frames = [l for l in lines if l['type'] == 'frame']
    ev = [l for l in lines if l['type'] == 'event' and l['kind'] == 'kick' and l.get('side') == side and l.get('detail') != 'miss']
    fi = 0
    for e in ev:
        i = idx.index((side, e['number']))
        # walk back from the kick's frame while within 0.5 m
        j = max(k for k in range(len(frames)) if frames[k]['t'] <= e['t']) if frames[0]['t'] <= e['t'] else 0
        t_start = frames[j]['t']
        while j > 0:
            f = frames[j]; r = f['robots'][i]; b = f['ball']
            if math.hypot(r[0]-b[0], r[1]-b[1]) > 0.5 or f['phase'] != 'playing': break
            t_start = f['t']; j -= 1
        attack = 1 if (side == 'home') == (frames[j]['half'] == 1) else -1
        x = e['x'] * attack
        third = 'own' if x < -1 else ('mid' if x < 1 else 'att')
        out[third].append(e['t'] - t_start)
for k, v in out.items():
    if v: print(team, k, f"n {len(v)} median {statistics.median(v):.1f} s, mean {statistics.mean(v):.1f}, >5 s: {sum(x>5 for x in v)}")
