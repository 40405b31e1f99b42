import gzip, json, sys, statistics, collections
team = sys.argv[1]; files = sys.argv[2:]
xs = collections.defaultdict(list); modes = collections.Counter()
for path in files:
    lines = [json.loads(l) for l in gzip.open(path, 'rt')]
    h = lines[0]; side = 'home' if h['home'] == team else 'away'
    last = None
    for l in lines:
        if l['type'] == 'frame': last = l; continue
        if l['type'] != 'decisions' or last is None or last['phase'] != 'playing': continue
        attack = 1 if (side == 'home') == (last['half'] == 1) else -1
        b = last['ball'][0] * attack
        third = 'own' if b < -1 else ('mid' if b < 1 else 'att')
        for d in l['robots']:
            if d['robot'][0] == side and d['role'] == 'P' and d.get('target'):
                xs[third].append(d['target'][0] * attack - b); modes[third, d.get('mode')] += 1
print(team, ' '.join(f"{t}: target x - ball x median {statistics.median(v):+.2f} (n {len(v)})" for t, v in xs.items()))
print('  modes', dict(modes))
