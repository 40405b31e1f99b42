"""Per goal conceded by TEAM: the kicks (events kind=kick) of the 15 s before, with positions."""
import gzip, json, sys, math
path, team = sys.argv[1], sys.argv[2]
lines = [json.loads(l) for l in gzip.open(path, 'rt')]
h = lines[0]
side = 'home' if h['home'] == team else 'away'
events = [l for l in lines if l['type'] == 'event']
kinds = sorted({e['kind'] for e in events})
print('kinds', kinds)
frames = [l for l in lines if l['type'] == 'frame']
def half_at(t):
    f = min(frames, key=lambda f: abs(f['t'] - t)); return f['half']
for g in events:
    if g['kind'] != 'goal' or g.get('side') == side:
        continue
    t = g['t']
    print(f"--- goal by {g.get('side')} at t={t:.1f}, half {half_at(t)}")
    for e in events:
        if t - 15 <= e['t'] <= t and e['kind'] in ('kick', 'touch', 'shot'):
            # our own-goal direction: home attacks +x in half 1
            attack = 1 if (side == 'home') == (half_at(e['t']) == 1) else -1
            mine = e.get('side') == side
            print(f"  {e['t']:.1f} {e['kind']:5s} {e.get('side')} {e.get('number')} at ({e.get('x',0)*attack:+.2f},{e.get('y',0)*attack:+.2f}) [our frame] {e.get('detail','')}")
