// soccermdp viewer: draws the wire messages of a live match or a replay (docs/viewer.md).
// Read-only: the page only asks the server to play, pause, step, change speed or seek.
"use strict";

(() => {
  const COLORS = {
    home: "#ffc107", away: "#00bcd4", best: "#ff0000", opp: "#0000ff", arrow: "#ff00ff",
    carpet: "#2e7d32", line: "#ffffff", ball: "#ff5722", outline: "#000000",
  };
  // matplotlib's viridis at 33 stops (linear between them: within 3 levels of the full map): the
  // heatmap's colour scale for V in [-1, 1], as in the figures
  const VIRIDIS = [
    [68, 1, 84], [71, 13, 96], [72, 24, 106], [72, 35, 116], [71, 45, 123], [69, 55, 129], [66, 64, 134],
    [62, 73, 137], [59, 82, 139], [55, 91, 141], [51, 99, 141], [47, 107, 142], [44, 114, 142],
    [41, 122, 142], [38, 130, 142], [35, 137, 142], [33, 145, 140], [31, 152, 139], [31, 160, 136],
    [34, 167, 133], [40, 174, 128], [50, 182, 122], [63, 188, 115], [78, 195, 107], [94, 201, 98],
    [112, 207, 87], [132, 212, 75], [152, 216, 62], [173, 220, 48], [194, 223, 35], [216, 226, 25],
    [236, 229, 27], [253, 231, 37],
  ];
  const KICK_SQUARE = 0.08; // m, side of a kick candidate's square
  const MARK_SQUARE = 0.16; // m, side of the red / blue squares
  const MAX_LERP_GAP = 0.3; // s of wall time: frames further apart are not interpolated

  const V = {
    connected: false, header: null, status: null, decisions: null, values: {}, events: [], end: null,
    framesReceived: 0, prev: null, cur: null, rendered: null, selected: null, heatmap: "none",
    renderCount: 0, fps: 0, fpsSamples: [], view: null, edgeMarks: [], believed: null,
  };
  window.soccerViewer = V;

  const $ = (id) => document.getElementById(id);
  const canvas = $("field");
  const ctx = canvas.getContext("2d");
  let ws = null;

  // ------------------------------------------------------------------ geometry
  function fieldGeom() {
    const f = (V.header && V.header.field) || { length: 6, width: 4, goal_width: 1.4, border: 0.7, goal_depth: 0.5 };
    return {
      L: f.length, W: f.width, G: f.goal_width, border: f.border ?? 0.7, depth: f.goal_depth ?? 0.5,
      robot: f.robot_radius ?? 0.12, ball: f.ball_radius ?? 0.0325,
      // the field preset's centre circle (logs that name none were refereed with 0.6 m)
      circle: f.centre_circle_radius ?? 0.6,
    };
  }

  function layout() {
    const g = fieldGeom();
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const ex = g.L / 2 + g.border, ey = g.W / 2 + g.border;
    const scale = Math.min(w / (2 * ex), h / (2 * ey));
    V.view = { scale, cx: w / 2, cy: h / 2, dpr };
  }

  // world (m) -> canvas CSS pixels
  function toCanvas(x, y) {
    const v = V.view;
    return [v.cx + x * v.scale, v.cy - y * v.scale];
  }
  function toWorld(px, py) {
    const v = V.view;
    return [(px - v.cx) / v.scale, (v.cy - py) / v.scale];
  }
  V.toCanvas = toCanvas;

  // ------------------------------------------------------------------ messages
  function robotKeys() {
    return (V.header && V.header.robots) || [];
  }

  function onMessage(msg) {
    switch (msg.type) {
      case "header":
        V.header = msg; V.prev = V.cur = null; V.decisions = null; V.values = {}; V.events = []; V.end = null;
        $("homeName").textContent = msg.home; $("awayName").textContent = msg.away;
        renderFeed();
        break;
      case "status":
        V.status = msg; renderStatus();
        break;
      case "reset":
        V.prev = V.cur = null; V.decisions = null; V.values = {}; V.events = []; V.end = null; renderFeed();
        break;
      case "frame": {
        const now = performance.now() / 1000;
        msg.arrival = now;
        V.prev = V.cur; V.cur = msg; V.framesReceived += 1;
        renderHud(msg);
        break;
      }
      case "decisions":
        V.decisions = msg;
        // value grids are logged sparsely (about once a second per robot): keep each robot's newest
        msg.robots.forEach((r) => { if (r.value) V.values[r.robot.join("-")] = r.value; });
        renderSelection();
        break;
      case "event":
        V.events.push(msg);
        if (V.events.length > 500) V.events.splice(0, V.events.length - 500);
        renderFeed();
        break;
      case "end":
        V.end = msg; renderFeed();
        break;
      default:
        break;
    }
  }

  function connect() {
    const proto = location.protocol === "https:" ? "wss:" : "ws:";
    ws = new WebSocket(`${proto}//${location.host}/ws`);
    ws.onopen = () => { V.connected = true; setConn(true); };
    ws.onclose = () => { V.connected = false; setConn(false); };
    ws.onmessage = (ev) => onMessage(JSON.parse(ev.data));
  }
  function send(obj) {
    if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(obj));
  }
  V.send = send;

  // ------------------------------------------------------------------ HUD
  function setConn(ok) {
    const el = $("conn");
    el.textContent = ok ? "connected" : "disconnected";
    el.className = ok ? "ok" : "bad";
  }
  function clockText(s) {
    const m = Math.floor(s / 60), r = Math.floor(s % 60);
    return `${m}:${String(r).padStart(2, "0")}`;
  }
  function renderHud(f) {
    $("scoreHome").textContent = f.score[0]; $("scoreAway").textContent = f.score[1];
    $("clock").textContent = clockText(f.clock);
    $("half").textContent = f.half === 1 ? "1st half" : "2nd half";
    $("phase").textContent = f.phase;
    $("simtime").textContent = `t = ${f.t.toFixed(1)} s`;
    const seek = $("seek");
    if (V.status && V.status.mode === "replay" && document.activeElement !== seek) {
      seek.value = f.t;
      $("seekLabel").textContent = ` ${f.t.toFixed(1)} / ${V.status.t1.toFixed(1)} s`;
    }
  }
  function renderStatus() {
    const s = V.status;
    $("play").textContent = s.paused ? "play" : "pause";
    $("speed").value = String(s.speed);
    const replay = s.mode === "replay";
    $("seekbox").hidden = !replay;
    if (replay) { $("seek").min = s.t0; $("seek").max = s.t1; }
    $("mode").textContent = `${s.mode}${s.paused ? ", paused" : ""}${s.finished ? ", finished" : ""}`;
  }
  function eventText(e) {
    const who = e.side ? ` ${e.side}${e.number != null ? " " + e.number : ""}` : "";
    const detail = e.detail ? ` (${e.detail})` : "";
    return `${e.t.toFixed(1)} s  ${e.kind}${who}${detail}`;
  }
  function renderFeed() {
    const ol = $("feed");
    const items = V.events.slice(-200).map(eventText);
    if (V.end) items.push(`end: ${V.end.score[0]} - ${V.end.score[1]}`);
    ol.replaceChildren(...items.reverse().map((t) => {
      const li = document.createElement("li"); li.textContent = t; return li;
    }));
  }

  function selectedDecision() {
    if (!V.selected || !V.decisions) return null;
    return V.decisions.robots.find((r) => r.robot[0] === V.selected[0] && r.robot[1] === V.selected[1]) || null;
  }
  function roleOf(side, number) {
    if (!V.decisions) return "";
    const r = V.decisions.robots.find((d) => d.robot[0] === side && d.robot[1] === number);
    return r ? r.role : "";
  }
  function qRange(d) {
    if (!d || !d.kicks || d.kicks.length === 0) return null;
    let lo = Infinity, hi = -Infinity;
    for (const k of d.kicks) { lo = Math.min(lo, k[2]); hi = Math.max(hi, k[2]); }
    return [lo, hi];
  }
  function renderSelection() {
    const d = selectedDecision();
    const info = $("selInfo");
    if (!V.selected) info.textContent = "click a robot to show its decision";
    else if (!d) info.textContent = `${V.selected[0]} ${V.selected[1]}: no decision yet`;
    else {
      const parts = [`${d.robot[0]} ${d.robot[1]}, role ${d.role}`];
      if (d.mode) parts.push(`mode ${d.mode}`);
      if (d.kick) parts.push(`best kick Q ${d.kick[2].toFixed(3)}`);
      if (d.opp_kick) parts.push(`opponents' best Q ${d.opp_kick[2].toFixed(3)}`);
      if (d.kicks) parts.push(`${d.kicks.length} kicks`);
      info.textContent = parts.join(" · ");
    }
    const range = qRange(d);
    const lg = $("qLegend"), c = lg.getContext("2d");
    c.clearRect(0, 0, lg.width, lg.height);
    if (range) {
      for (let i = 0; i < 200; i++) { const l = grayLevel(i / 199); c.fillStyle = `rgb(${l},${l},${l})`; c.fillRect(10 + i, 2, 1, 14); }
      c.fillStyle = "#eee"; c.font = "11px sans-serif";
      c.fillText(`Q ${range[0].toFixed(2)}`, 10, 30); c.fillText(`${range[1].toFixed(2)} (better)`, 150, 30);
    }
    const hi = $("heatInfo");
    if (V.heatmap === "none") hi.textContent = "";
    else if (!d) hi.textContent = "select a robot: the heatmap is its own value grid";
    else if (!valueOf(d)) hi.textContent = "this robot's decision carries no value grid";
    else hi.textContent = `V with ${V.heatmap === "own" ? "its team" : "the opponents"} in control`;
  }
  function renderHeatLegend() {
    const lg = $("heatLegend"), c = lg.getContext("2d");
    c.clearRect(0, 0, lg.width, lg.height);
    if (V.heatmap === "none") return;
    for (let i = 0; i < 200; i++) { c.fillStyle = viridis(-1 + 2 * i / 199); c.fillRect(10 + i, 2, 1, 14); }
    c.fillStyle = "#eee"; c.font = "11px sans-serif";
    c.fillText("-1 they score", 10, 30); c.fillText("0", 106, 30); c.fillText("we score +1", 148, 30);
  }

  // ------------------------------------------------------------------ colours
  function grayLevel(u) { return Math.round(16 + 224 * Math.max(0, Math.min(1, u))); }
  function viridis(v) {
    const u = Math.max(0, Math.min(1, (v + 1) / 2)) * (VIRIDIS.length - 1);
    const i = Math.min(VIRIDIS.length - 2, Math.floor(u)), a = u - i;
    const c = VIRIDIS[i].map((x, k) => Math.round(x + a * (VIRIDIS[i + 1][k] - x)));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }

  // ------------------------------------------------------------------ drawing
  function lerpAngle(a, b, u) {
    let d = b - a;
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    return a + u * d;
  }
  function currentFrame(now) {
    const cur = V.cur, prev = V.prev;
    if (!cur) return null;
    const gap = prev ? cur.arrival - prev.arrival : 0;
    if (!prev || gap <= 0 || gap > MAX_LERP_GAP || cur.t <= prev.t || cur.t - prev.t > 1.0) {
      return { frame: cur, t: cur.t, exact: true };
    }
    const u = Math.min(1, (now - cur.arrival) / gap);
    if (u >= 1) return { frame: cur, t: cur.t, exact: true };
    const mix = (a, b) => a + u * (b - a);
    const f = {
      ball: [mix(prev.ball[0], cur.ball[0]), mix(prev.ball[1], cur.ball[1])],
      robots: cur.robots.map((r, k) => {
        const p = prev.robots[k];
        return [mix(p[0], r[0]), mix(p[1], r[1]), lerpAngle(p[2], r[2], u), r[3]];
      }),
      half: cur.half,
    };
    return { frame: f, t: mix(prev.t, cur.t), exact: false };
  }

  function rectAt(x, y, side, fill, stroke) {
    const [px, py] = toCanvas(x, y);
    const s = Math.max(3, side * V.view.scale);
    ctx.fillStyle = fill;
    ctx.fillRect(px - s / 2, py - s / 2, s, s);
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 1; ctx.strokeRect(px - s / 2, py - s / 2, s, s); }
  }

  function drawField(g, half) {
    const v = V.view;
    ctx.fillStyle = COLORS.carpet;
    ctx.fillRect(0, 0, canvas.clientWidth, canvas.clientHeight);
    const lw = Math.max(1.5, 0.05 * v.scale);
    ctx.strokeStyle = COLORS.line; ctx.lineWidth = lw;
    const [x0, y0] = toCanvas(-g.L / 2, g.W / 2);
    ctx.strokeRect(x0, y0, g.L * v.scale, g.W * v.scale);
    ctx.beginPath();
    const [mx0, my0] = toCanvas(0, g.W / 2), [mx1, my1] = toCanvas(0, -g.W / 2);
    ctx.moveTo(mx0, my0); ctx.lineTo(mx1, my1); ctx.stroke();
    const [cx, cy] = toCanvas(0, 0);
    ctx.beginPath(); ctx.arc(cx, cy, g.circle * v.scale, 0, 2 * Math.PI); ctx.stroke();
    ctx.fillStyle = COLORS.line; ctx.beginPath(); ctx.arc(cx, cy, lw, 0, 2 * Math.PI); ctx.fill();
    // penalty areas: 0.1 L deep, G + 1.6 m wide (at most the field), as the skills use them
    const pd = 0.1 * g.L, pw = Math.min(g.W / 2, g.G / 2 + 0.8);
    for (const sgn of [-1, 1]) {
      const [ax, ay] = toCanvas(sgn < 0 ? -g.L / 2 : g.L / 2 - pd, pw);
      ctx.strokeRect(ax, ay, pd * v.scale, 2 * pw * v.scale);
    }
    // goals: coloured by the team that defends them (HOME defends x < 0 in the first half)
    for (const sgn of [-1, 1]) {
      const defender = (sgn < 0) === (half === 1) ? "home" : "away";
      const gx = sgn < 0 ? -g.L / 2 - g.depth : g.L / 2;
      const [gx0, gy0] = toCanvas(gx, g.G / 2);
      ctx.globalAlpha = 0.45; ctx.fillStyle = COLORS[defender];
      ctx.fillRect(gx0, gy0, g.depth * v.scale, g.G * v.scale);
      ctx.globalAlpha = 1; ctx.strokeStyle = COLORS.line; ctx.lineWidth = lw;
      ctx.strokeRect(gx0, gy0, g.depth * v.scale, g.G * v.scale);
    }
  }

  function valueOf(d) {
    return d.value || V.values[d.robot.join("-")] || null;
  }
  function drawHeatmap(d, g) {
    const grid = valueOf(d), layer = grid[V.heatmap];
    if (!layer) return;
    const xs = grid.x, ys = grid.y;
    const dx = xs.length > 1 ? xs[1] - xs[0] : g.L, dy = ys.length > 1 ? ys[1] - ys[0] : g.W;
    for (let i = 0; i < xs.length; i++) {
      for (let j = 0; j < ys.length; j++) {
        const [px, py] = toCanvas(xs[i] - dx / 2, ys[j] + dy / 2);
        ctx.fillStyle = viridis(layer[i][j]);
        ctx.fillRect(px, py, dx * V.view.scale + 0.5, dy * V.view.scale + 0.5);
      }
    }
  }

  function drawArrow(x0, y0, x1, y1) {
    const [a, b] = toCanvas(x0, y0), [c, d] = toCanvas(x1, y1);
    const len = Math.hypot(c - a, d - b);
    if (len < 2) return;
    const ux = (c - a) / len, uy = (d - b) / len, head = Math.max(8, 0.15 * V.view.scale);
    ctx.strokeStyle = COLORS.arrow; ctx.fillStyle = COLORS.arrow;
    ctx.lineWidth = Math.max(3, 0.04 * V.view.scale);
    ctx.beginPath(); ctx.moveTo(a, b); ctx.lineTo(c - ux * head * 0.8, d - uy * head * 0.8); ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(c, d);
    ctx.lineTo(c - ux * head - uy * head * 0.5, d - uy * head + ux * head * 0.5);
    ctx.lineTo(c - ux * head + uy * head * 0.5, d - uy * head - ux * head * 0.5);
    ctx.closePath(); ctx.fill();
  }

  // the robot's kick candidates, shaded by Q (lighter is better), under the robots
  function drawKicks(d) {
    const range = qRange(d);
    if (!range) return;
    const span = range[1] - range[0];
    for (const k of d.kicks) {
      const l = grayLevel(span > 1e-12 ? (k[2] - range[0]) / span : 0.5);
      rectAt(k[0], k[1], KICK_SQUARE, `rgb(${l},${l},${l})`, null);
    }
  }
  // its arrow to its target, the opponents' best kick (blue) and its own best kick (red), on top
  function drawMarks(d, robotPos) {
    if (d.target && robotPos) drawArrow(robotPos[0], robotPos[1], d.target[0], d.target[1]);
    if (d.opp_kick) markAt(d.opp_kick[0], d.opp_kick[1], COLORS.opp);
    if (d.kick) markAt(d.kick[0], d.kick[1], COLORS.best);
  }
  // a red / blue square; a target beyond the canvas (a long kick from near a line) is drawn on the
  // canvas edge, with a triangle pointing to where it lies
  function markAt(x, y, fill) {
    const [px, py] = toCanvas(x, y);
    const s = Math.max(3, MARK_SQUARE * V.view.scale), m = s / 2 + 2;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    const cx = Math.min(Math.max(px, m), w - m), cy = Math.min(Math.max(py, m), h - m);
    if (cx === px && cy === py) { rectAt(x, y, MARK_SQUARE, fill, "#ffffff"); return; }
    const [wx, wy] = toWorld(cx, cy);
    rectAt(wx, wy, MARK_SQUARE, fill, "#ffffff");
    const len = Math.hypot(px - cx, py - cy), ux = (px - cx) / len, uy = (py - cy) / len;
    const tip = s * 0.9, base = s * 0.45;
    const bx = cx + ux * (s / 2 + 1), by = cy + uy * (s / 2 + 1);
    ctx.fillStyle = fill; ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(bx + ux * tip * 0.5 - uy * base, by + uy * tip * 0.5 + ux * base);
    ctx.lineTo(bx + ux * tip * 0.5 + uy * base, by + uy * tip * 0.5 - ux * base);
    ctx.lineTo(bx + ux * tip, by + uy * tip);
    ctx.closePath(); ctx.fill(); ctx.stroke();
    V.edgeMarks.push([fill, cx, cy]);
  }
  // where the robot believed the ball was: the centre of its kick ring (MODEL.md's kick targets are
  // the ball plus equally spaced directions, so their mean is the ball), a hollow ball
  function drawBelieved(d, g) {
    if (!d.kicks || d.kicks.length < 3) return;
    let sx = 0, sy = 0;
    for (const k of d.kicks) { sx += k[0]; sy += k[1]; }
    const [px, py] = toCanvas(sx / d.kicks.length, sy / d.kicks.length);
    ctx.strokeStyle = COLORS.ball; ctx.lineWidth = 2; ctx.setLineDash([3, 2]);
    ctx.beginPath(); ctx.arc(px, py, Math.max(5, 1.4 * g.ball * V.view.scale), 0, 2 * Math.PI); ctx.stroke();
    ctx.setLineDash([]);
    V.believed = [sx / d.kicks.length, sy / d.kicks.length];
  }

  function drawRobots(f, g) {
    const keys = robotKeys();
    const s = V.view.scale, rad = Math.max(6, g.robot * s);
    ctx.font = `bold ${Math.max(10, Math.round(rad * 0.9))}px sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    f.robots.forEach((r, k) => {
      const key = keys[k] || ["home", k + 1];
      const [px, py] = toCanvas(r[0], r[1]);
      const sel = V.selected && V.selected[0] === key[0] && V.selected[1] === key[1];
      ctx.fillStyle = COLORS[key[0]] || "#ccc";
      ctx.beginPath(); ctx.arc(px, py, rad, 0, 2 * Math.PI); ctx.fill();
      ctx.lineWidth = sel ? 3 : 1.5; ctx.strokeStyle = sel ? "#ffffff" : COLORS.outline; ctx.stroke();
      // heading
      ctx.strokeStyle = COLORS.outline; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(px, py);
      ctx.lineTo(px + Math.cos(r[2]) * rad * 1.5, py - Math.sin(r[2]) * rad * 1.5); ctx.stroke();
      ctx.fillStyle = COLORS.outline;
      ctx.fillText(`${key[1]}${roleOf(key[0], key[1])}`, px, py + rad + 9 > canvas.clientHeight ? py - rad - 9 : py + rad + 9);
    });
  }

  function drawBall(b, g) {
    const [px, py] = toCanvas(b[0], b[1]);
    ctx.fillStyle = COLORS.ball; ctx.strokeStyle = COLORS.outline; ctx.lineWidth = 1;
    ctx.beginPath(); ctx.arc(px, py, Math.max(4, g.ball * V.view.scale), 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  }

  function draw(now) {
    layout();
    const g = fieldGeom();
    ctx.setTransform(V.view.dpr, 0, 0, V.view.dpr, 0, 0);
    const shown = currentFrame(now);
    drawField(g, shown ? shown.frame.half : 1);
    if (!shown) { V.rendered = null; return; }
    const f = shown.frame;
    const d = selectedDecision();
    if (d && valueOf(d) && V.heatmap !== "none") { drawHeatmap(d, g); drawLinesOnly(g); }
    const k = d ? robotKeys().findIndex((x) => x[0] === d.robot[0] && x[1] === d.robot[1]) : -1;
    if (d) drawKicks(d);
    drawRobots(f, g);
    drawBall(f.ball, g);
    V.edgeMarks = []; V.believed = null;
    if (d) { drawBelieved(d, g); drawMarks(d, k >= 0 ? f.robots[k] : null); }
    V.rendered = { t: shown.t, exact: shown.exact, frames: V.framesReceived };
  }
  function drawLinesOnly(g) {
    const v = V.view;
    ctx.strokeStyle = COLORS.line; ctx.lineWidth = Math.max(1.5, 0.05 * v.scale);
    const [x0, y0] = toCanvas(-g.L / 2, g.W / 2);
    ctx.strokeRect(x0, y0, g.L * v.scale, g.W * v.scale);
  }

  // ------------------------------------------------------------------ frame loop (counts the frame rate)
  let fpsStart = performance.now(), fpsCount = 0;
  function tick(ts) {
    draw(ts / 1000);
    V.renderCount += 1; fpsCount += 1;
    if (ts - fpsStart >= 1000) {
      V.fps = (1000 * fpsCount) / (ts - fpsStart);
      V.fpsSamples.push(V.fps);
      if (V.fpsSamples.length > 120) V.fpsSamples.shift();
      fpsStart = ts; fpsCount = 0;
    }
    requestAnimationFrame(tick);
  }

  // ------------------------------------------------------------------ input
  canvas.addEventListener("click", (ev) => {
    if (!V.cur || !V.view) return;
    const rect = canvas.getBoundingClientRect();
    const [wx, wy] = toWorld(ev.clientX - rect.left, ev.clientY - rect.top);
    const g = fieldGeom(), keys = robotKeys();
    let best = null, bestD = Math.max(2 * g.robot, 0.25);
    V.cur.robots.forEach((r, k) => {
      const dd = Math.hypot(r[0] - wx, r[1] - wy);
      if (dd < bestD && keys[k]) { best = keys[k]; bestD = dd; }
    });
    V.selected = best;
    renderSelection();
  });
  $("play").addEventListener("click", () => send({ cmd: V.status && V.status.paused ? "play" : "pause" }));
  $("step").addEventListener("click", () => send({ cmd: "step" }));
  $("speed").addEventListener("change", (ev) => send({ cmd: "speed", value: Number(ev.target.value) }));
  $("seek").addEventListener("change", (ev) => { send({ cmd: "seek", t: Number(ev.target.value) }); ev.target.blur(); });
  $("heatmap").addEventListener("change", (ev) => { V.heatmap = ev.target.value; renderSelection(); renderHeatLegend(); });

  connect();
  requestAnimationFrame(tick);
})();
