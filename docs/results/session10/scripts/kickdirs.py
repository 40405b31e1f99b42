"""Our kicks by field third and direction (ball velocity just after), and what followed."""
import gzip, json, sys, math, glob, collections
team = sys.argv[1]; files = sys.argv[2:]
tab = collections.Counter(); ga = collections.Counter(); lost = collections.Counter()
for path in files:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    frames = [l for l in lines if l['type'] == 'frame']
    ft = [f['t'] for f in frames]
    import bisect
    ev = [l for l in lines if l['type'] == 'event']
    goals_against = [e['t'] for e in ev if e['kind'] == 'goal' and e.get('side') != side]
    touches = [(e['t'], e.get('side')) for e in ev if e['kind'] in ('kick', 'touch') and e.get('detail') != 'miss']
    for e in ev:
        if e['kind'] != 'kick' or e.get('side') != side or e.get('detail') == 'miss':
            continue
        i = bisect.bisect_left(ft, e['t'] + 0.3)
        if i >= len(frames): continue
        f = frames[i]; vx, vy = f['ball'][2], f['ball'][3]
        attack = 1 if (side == 'home') == (f['half'] == 1) else -1
        x = e['x'] * attack; c = (vx * attack) / (math.hypot(vx, vy) or 1)
        third = 'own' if x < -1 else ('mid' if x < 1 else 'att')
        d = 'fwd' if c > 0.5 else ('back' if c < -0.5 else 'side')
        tab[third, d] += 1
        if any(e['t'] < g <= e['t'] + 15 for g in goals_against): ga[third, d] += 1
        nxt = next((s for t, s in touches if t > e['t'] + 0.5), None)
        if nxt is not None and nxt != side: lost[third, d] += 1
print(f"{team}: kicks by third x direction: n, next touch theirs, goal against within 15 s")
for third in ('own', 'mid', 'att'):
    print('  ', third, '  '.join(f"{d}: {tab[third,d]:3d} {lost[third,d]:3d} {ga[third,d]:2d}" for d in ('fwd', 'side', 'back')))
