"""How often our kicker's chosen kick direction jumps (> 30 deg between decisions 0.1 s apart), by third,
and seconds the ball spends within 1 m of our kicker before it kicks (approach time)."""
import gzip, json, sys, math, collections
team = sys.argv[1]; files = sys.argv[2:]
n = collections.Counter(); flips = collections.Counter()
for path in files:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    last_frame = None; prev = None
    for l in lines:
        if l['type'] == 'frame': last_frame = l; continue
        if l['type'] != 'decisions' or last_frame is None or last_frame['phase'] != 'playing': continue
        b = last_frame['ball']
        attack = 1 if (side == 'home') == (last_frame['half'] == 1) else -1
        third = 'own' if b[0]*attack < -1 else ('mid' if b[0]*attack < 1 else 'att')
        ks = [d for d in l['robots'] if d['robot'][0] == side and d['role'] == 'K' and d.get('kick')]
        if not ks: prev = None; continue
        d = ks[0]; k = d['kick']
        ang = math.atan2(k[1]-b[1], k[0]-b[0])
        key = (tuple(d['robot']),)
        if prev is not None and prev[0] == key:
            n[third] += 1
            if abs(math.remainder(ang - prev[1], 2*math.pi)) > math.radians(30): flips[third] += 1
        prev = (key, ang)
print(team, '  '.join(f"{t}: {flips[t]}/{n[t]} = {flips[t]/max(n[t],1):.3f}" for t in ('own','mid','att')))
