// goalmine replay: one game log drawn on a canvas, its shots and the paper
// policy's view of each. Every number comes from the page's data (packed by
// goalmine.view from the Rust readers and the Rust policy); nothing here
// knows a pitch size or a goal width of its own.
"use strict";
(function () {
  const DATA = JSON.parse(document.getElementById("goalmine-data").textContent);
  if (DATA.version !== 1) throw new Error("goalmine replay: unknown data version " + DATA.version);

  const PITCH_COLOUR = "#3a7d44";
  const LINE_COLOUR = "#e8f0ea";
  const TEAM_COLOUR = { l: "#f2c12e", r: "#5aa0ff" };
  const GOALIE_COLOUR = { l: "#c06b00", r: "#1f4fb5" };
  const NO_VALUE = "#8a8a8a";
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
  const TRAIL = 12;

  // ---- data ----------------------------------------------------------------
  const ARRAYS = { i8: Int8Array, u8: Uint8Array, i16: Int16Array, i32: Int32Array };
  function decode(col) {
    const bin = atob(col.b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    const T = ARRAYS[col.dtype];
    return new T(bytes.buffer, 0, bytes.length / T.BYTES_PER_ELEMENT);
  }
  const F = {};
  for (const name of Object.keys(DATA.frames)) F[name] = decode(DATA.frames[name]);
  const N = DATA.n;
  const POS = DATA.scale.position;
  const BODY = DATA.scale.body;
  const P = DATA.pitch;
  const GOAL_HALF = DATA.params.goal_width / 2;
  const BITS = DATA.state_bits;
  const SHOTS = DATA.shots;
  const FEATURE_INDEX = {};
  DATA.features.forEach((f, i) => { FEATURE_INDEX[f.name] = i; });
  const STEP_MS = DATA.params.simulator_step;

  // ---- state ---------------------------------------------------------------
  const S = { frame: 0, playing: false, speed: 1, shot: null, zoom: false, acc: 0, last: null };

  // ---- canvas and scale ----------------------------------------------------
  const canvas = document.getElementById("pitch");
  const ctx = canvas.getContext("2d");
  const VIEW_HALF_X = P.half_length + P.margin;
  const VIEW_HALF_Y = P.half_width + P.margin;
  canvas.height = Math.round(canvas.width * VIEW_HALF_Y / VIEW_HALF_X);
  // The view: the whole pitch, or (zoom) the third around the selected shot's goal.
  const V = { x0: -VIEW_HALF_X, y0: -VIEW_HALF_Y, k: canvas.width / (2 * VIEW_HALF_X) };
  let K = V.k; // pixels per metre
  const sx = (x) => (x - V.x0) * K;
  const sy = (y) => (y - V.y0) * K;
  function setView() {
    const shot = S.shot === null ? null : SHOTS[S.shot];
    if (S.zoom && shot) {
      const w = P.half_length;
      const s = shot.side === "l" ? 1 : -1;
      V.k = canvas.width / w;
      V.x0 = s > 0 ? P.half_length + P.margin - w : -P.half_length - P.margin;
      V.y0 = -(canvas.height / V.k) / 2;
    } else {
      V.x0 = -VIEW_HALF_X; V.y0 = -VIEW_HALF_Y; V.k = canvas.width / (2 * VIEW_HALF_X);
    }
    K = V.k;
    PLAYER_R = Math.min(1.1, 13 / K);
  }
  let PLAYER_R = 1.1; // drawn radius (m): readable, not physical

  function player(i, k) {
    const j = i * 22 + k;
    return {
      side: k < 11 ? "l" : "r", unum: (k % 11) + 1,
      x: F.px[j] / POS, y: F.py[j] / POS, body: F.body[j] / BODY,
      stamina: F.stamina[j], type: F.type[j], state: F.state[j],
    };
  }
  const enabled = (p) => p.state !== 0;
  const isGoalie = (p) => (p.state & BITS.goalie) !== 0;

  // ---- colours ---------------------------------------------------------------
  function mix(a, b, t) { return a.map((v, i) => Math.round(v + (b[i] - v) * t)); }
  function ramp(stops, v) {
    if (v === null || v === undefined || !isFinite(v)) return NO_VALUE;
    v = Math.min(1, Math.max(0, v));
    const n = stops.length - 1;
    const i = Math.min(n - 1, Math.floor(v * n));
    const c = mix(stops[i], stops[i + 1], v * n - i);
    return "#" + c.map((x) => x.toString(16).padStart(2, "0")).join("");
  }
  // P(inside posts): red - yellow - green; model score: dark blue - cyan - white.
  const pColour = (p) => ramp([[220, 38, 38], [250, 204, 21], [34, 197, 94]], p);
  const scoreColour = (s) => ramp([[30, 27, 120], [14, 165, 233], [240, 249, 255]], s);

  // ---- drawing ---------------------------------------------------------------
  function line(x0, y0, x1, y1) { ctx.beginPath(); ctx.moveTo(sx(x0), sy(y0)); ctx.lineTo(sx(x1), sy(y1)); ctx.stroke(); }
  function rect(x0, y0, w, h) { ctx.strokeRect(sx(x0), sy(y0), w * K, h * K); }
  function disc(x, y, r, fill, stroke) {
    ctx.beginPath(); ctx.arc(sx(x), sy(y), r * K, 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.stroke(); }
  }

  function drawPitch() {
    ctx.fillStyle = PITCH_COLOUR;
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.strokeStyle = LINE_COLOUR;
    ctx.lineWidth = 1.5;
    const L = P.half_length, W = P.half_width;
    rect(-L, -W, P.length, P.width);
    line(0, -W, 0, W);
    disc(0, 0, P.center_circle_r, null, LINE_COLOUR);
    disc(0, 0, 0.3, LINE_COLOUR);
    for (const s of [-1, 1]) {
      const gx = s * L;
      rect(s > 0 ? gx - P.penalty_area_length : gx, -P.penalty_area_width / 2, P.penalty_area_length, P.penalty_area_width);
      rect(s > 0 ? gx - P.goal_area_length : gx, -P.goal_area_width / 2, P.goal_area_length, P.goal_area_width);
      disc(gx - s * P.penalty_spot_dist, 0, 0.3, LINE_COLOUR);
      ctx.lineWidth = 3;
      rect(s > 0 ? gx : gx - P.goal_depth, -GOAL_HALF, P.goal_depth, 2 * GOAL_HALF);
      ctx.lineWidth = 1.5;
      for (const ys of [-1, 1]) disc(gx - s * P.post_radius, ys * (GOAL_HALF + P.post_radius), 0.25, LINE_COLOUR);
    }
  }

  function drawBall(i) {
    ctx.strokeStyle = "rgba(255,255,255,0.45)";
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let t = Math.max(0, i - TRAIL); t <= i; t++) {
      const x = sx(F.ball_x[t] / POS), y = sy(F.ball_y[t] / POS);
      if (t === Math.max(0, i - TRAIL)) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.lineWidth = 1;
    disc(F.ball_x[i] / POS, F.ball_y[i] / POS, 0.55, "#ffffff", "#000000");
  }

  function drawPlayers(i) {
    ctx.font = `bold ${Math.round(PLAYER_R * K * 1.1)}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (let k = 0; k < 22; k++) {
      const p = player(i, k);
      if (!enabled(p)) continue;
      const g = isGoalie(p);
      ctx.lineWidth = g ? 3 : 1;
      disc(p.x, p.y, PLAYER_R, g ? GOALIE_COLOUR[p.side] : TEAM_COLOUR[p.side], g ? "#ffffff" : "#000000");
      const a = p.body * Math.PI / 180;
      ctx.strokeStyle = "#000000";
      ctx.lineWidth = 2;
      line(p.x, p.y, p.x + 1.9 * PLAYER_R * Math.cos(a), p.y + 1.9 * PLAYER_R * Math.sin(a));
      ctx.fillStyle = g ? "#ffffff" : "#000000";
      ctx.fillText(String(p.unum), sx(p.x), sy(p.y) + 1);
      if (p.state & (BITS.kick | BITS.tackle)) disc(p.x, p.y, PLAYER_R + 0.5, null, "#ffffff");
    }
    ctx.lineWidth = 1;
  }

  // The goal attacked by the shooter and the sign that turns the shot
  // variables' normalised frame (attacked goal at +x) into the log's.
  function shotSign(shot) { return shot.side === "l" ? 1 : -1; }

  function targetMarks(shot) {
    const v = shot.view;
    if (!v) return [];
    const s = shotSign(shot);
    return v.targets.map((t, i) => ({
      index: i, x: t.x, y: t.y, p: t.p, score: t.score, kept: t.kept, chosen: v.chosen === i,
      p_colour: pColour(t.p), score_colour: scoreColour(t.score),
      // the score row sits inside the goal, behind the P row on the line
      score_x: t.x + s * P.goal_depth * 0.55,
    }));
  }

  function drawShot(i) {
    const shot = S.shot === null ? null : SHOTS[S.shot];
    if (!shot || shot.frame === null) return;
    const end = shot.outcome_frame === null ? shot.frame : shot.outcome_frame;
    if (i < shot.frame || i > end + 10) return;
    const k = shot.frame;
    const bx = F.ball_x[k] / POS, by = F.ball_y[k] / POS;
    const s = shotSign(shot);
    const v = shot.view;
    if (v && v.goalie) {
      ctx.setLineDash([4, 3]);
      ctx.lineWidth = 2;
      disc(v.goalie.x, v.goalie.y, v.goalie.reach, "rgba(255,255,255,0.15)", "#ffffff");
      ctx.setLineDash([]);
    }
    // the shot line: the kick's aim on the goal line (target_y, normalised), and the ball's real path
    const ty = shot.features[FEATURE_INDEX.target_y];
    if (ty !== null) {
      ctx.strokeStyle = "#ff4fd8"; ctx.lineWidth = 2.5;
      line(bx, by, s * P.half_length, s * ty);
    }
    ctx.strokeStyle = "rgba(255,255,255,0.8)"; ctx.lineWidth = 1.5; ctx.setLineDash([2, 3]);
    ctx.beginPath();
    for (let t = k; t <= Math.min(end, N - 1); t++) {
      const x = sx(F.ball_x[t] / POS), y = sy(F.ball_y[t] / POS);
      if (t === k) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke(); ctx.setLineDash([]);
    ctx.lineWidth = 1;
    for (const m of targetMarks(shot)) {
      if (m.chosen) { ctx.strokeStyle = "#ffffff"; ctx.lineWidth = 1; line(bx, by, m.x, m.y); }
      disc(m.x, m.y, 0.42, m.p_colour, m.kept ? "#000000" : null);
      disc(m.score_x, m.y, 0.42, m.score_colour, null);
      if (m.chosen) { ctx.lineWidth = 3; disc(m.x, m.y, 0.7, null, "#ffffff"); ctx.lineWidth = 1; }
    }
  }

  function render() {
    const i = S.frame;
    setView();
    drawPitch();
    drawShot(i);
    drawPlayers(i);
    drawBall(i);
    updateBar(i);
    const st = JSON.stringify(state());
    document.getElementById("gm-state").textContent = st;
  }

  // ---- text ------------------------------------------------------------------
  const $ = (id) => document.getElementById(id);
  $("team-l").textContent = DATA.teams[0];
  $("team-r").textContent = DATA.teams[1];
  function clock(t) {
    const sec = Math.floor(t * STEP_MS / 1000);
    return `${Math.floor(sec / 60)}:${String(sec % 60).padStart(2, "0")}`;
  }
  function updateBar(i) {
    $("score").textContent = `${F.score_l[i]} : ${F.score_r[i]}`;
    const st = F.stoppage[i] ? `+${F.stoppage[i]}` : "";
    $("clock").textContent = `cycle ${F.time[i]}${st} (${clock(F.time[i])})`;
    $("mode").textContent = DATA.play_modes[F.mode[i]] || "";
    $("slider").value = String(i);
    $("play").textContent = S.playing ? "pause" : "play";
  }
  const fmt = (v, d = 3) => (v === null || v === undefined || !isFinite(v)) ? "–" : Number(v).toFixed(d);

  function buildShotList() {
    $("shot-count").textContent = `(${SHOTS.length})`;
    const list = $("shot-list"), tl = $("timeline");
    SHOTS.forEach((shot, k) => {
      const li = document.createElement("li");
      li.className = shot.class;
      li.dataset.shot = String(k);
      const sc = shot.score === null ? "" : ` · score ${fmt(shot.score, 2)}`;
      li.textContent = `${shot.cycle} ${shot.side}${shot.unum} ${shot.outcome}${sc}`;
      li.addEventListener("click", () => selectShot(k));
      list.appendChild(li);
      if (shot.frame === null) return;
      const tick = document.createElement("div");
      tick.className = "tick " + shot.class;
      tick.style.left = `calc(${(100 * shot.frame / Math.max(1, N - 1)).toFixed(3)}% - 1px)`;
      tick.title = li.textContent;
      tick.addEventListener("click", () => selectShot(k));
      tl.appendChild(tick);
    });
  }

  function showShotPanel() {
    const panel = $("shot-panel");
    for (const li of document.querySelectorAll("#shot-list li")) li.classList.toggle("selected", Number(li.dataset.shot) === S.shot);
    if (S.shot === null) { panel.hidden = true; return; }
    const shot = SHOTS[S.shot];
    panel.hidden = false;
    $("shot-title").textContent = `Shot ${S.shot + 1}: ${DATA.teams[shot.side === "l" ? 0 : 1]} ${shot.unum}, cycle ${shot.cycle}, ${shot.outcome}`;
    const v = shot.view;
    let d;
    if (!v && shot.penalty_shootout) d = "A penalty shoot-out kick: the paper's policy aims at the opponents' goal, so no policy view.";
    else if (!v) d = "The kick's show is not in the log: no policy view.";
    else if (!DATA.model) d = "No model (--model): targets coloured by P(inside posts) only; the policy cannot decide.";
    else if (!v.in_range) d = `Paper policy: no shot (the ball is beyond ${v.max_distance} m of the goal centre, where it does not look).`;
    else if (v.chosen === null) d = `Paper policy: no shot (no target with P(inside posts) ≥ ${v.p_min} scores above ${v.score_min}).`;
    else {
      const t = v.targets[v.chosen];
      d = `Paper policy: shoot at y = ${fmt(t.y, 2)} (target ${v.chosen + 1} of ${v.targets.length}), P(inside posts) ${fmt(t.p, 2)}, score ${fmt(t.score, 2)}.`;
    }
    if (shot.score !== null) d += ` The model scores the kick made ${fmt(shot.score, 3)}.`;
    $("decision").textContent = d;
    $("legend").textContent = "Targets: on the goal line P(inside posts) (red 0 – green 1; ringed: kept, ≥ p_min); inside the goal the model score (dark 0 – light 1). Dashed circle: goalie's catch reach. Pink: the kick's aim.";
    const tbody = document.querySelector("#targets tbody");
    tbody.innerHTML = "";
    for (const m of targetMarks(shot)) {
      const tr = document.createElement("tr");
      if (m.chosen) tr.className = "chosen";
      const cells = [[String(m.index + 1)], [fmt(m.y, 2)], [fmt(m.p, 2), m.p_colour], [fmt(m.score, 2), m.score_colour],
                     [m.kept ? "yes" : "no"]];
      for (const [text, colour] of cells) {
        const td = document.createElement("td");
        td.textContent = text;
        if (colour) { td.className = "swatch"; td.style.background = colour; }
        tr.appendChild(td);
      }
      tbody.appendChild(tr);
    }
    const body = document.querySelector("#variables tbody");
    body.innerHTML = "";
    DATA.features.forEach((f, i) => {
      const tr = document.createElement("tr");
      tr.title = f.doc;
      for (const text of [f.name, fmt(shot.features[i]), f.unit]) {
        const td = document.createElement("td"); td.textContent = text; tr.appendChild(td);
      }
      body.appendChild(tr);
    });
  }

  // ---- control ---------------------------------------------------------------
  function setFrame(i) {
    S.frame = Math.max(0, Math.min(N - 1, Math.round(i)));
    render();
  }
  function frameOfCycle(c) {
    for (let i = 0; i < N; i++) if (F.time[i] >= c) return i;
    return N - 1;
  }
  function selectShot(k) {
    if (k === null || k < 0 || k >= SHOTS.length) { S.shot = null; showShotPanel(); render(); return; }
    S.shot = k;
    S.playing = false;
    showShotPanel();
    setFrame(SHOTS[k].frame === null ? frameOfCycle(SHOTS[k].cycle) : SHOTS[k].frame);
  }
  function stepShot(dir) {
    if (!SHOTS.length) return;
    let k;
    if (dir > 0) {
      k = SHOTS.findIndex((s) => s.frame !== null && s.frame > S.frame);
      if (k < 0) k = 0;
    } else {
      k = -1;
      SHOTS.forEach((s, j) => { if (s.frame !== null && s.frame < S.frame) k = j; });
      if (k < 0) k = SHOTS.length - 1;
    }
    selectShot(k);
  }
  function setSpeed(v) {
    S.speed = v;
    $("speed").value = String(v);
    render();
  }
  function togglePlay() {
    S.playing = !S.playing;
    S.last = null; S.acc = 0;
    if (S.playing) requestAnimationFrame(tick);
    render();
  }
  function tick(now) {
    if (!S.playing) return;
    if (S.last !== null) {
      S.acc += (now - S.last) * S.speed / STEP_MS;
      const steps = Math.floor(S.acc);
      if (steps > 0) {
        S.acc -= steps;
        if (S.frame + steps >= N - 1) S.playing = false;
        setFrame(S.frame + steps);
      }
    }
    S.last = now;
    if (S.playing) requestAnimationFrame(tick); else render();
  }

  const slider = $("slider");
  slider.max = String(N - 1);
  slider.addEventListener("input", () => setFrame(Number(slider.value)));
  const speedSel = $("speed");
  for (const v of SPEEDS) {
    const o = document.createElement("option");
    o.value = String(v); o.textContent = `${v}x`;
    speedSel.appendChild(o);
  }
  speedSel.value = "1";
  speedSel.addEventListener("change", () => setSpeed(Number(speedSel.value)));
  $("play").addEventListener("click", togglePlay);
  $("step-back").addEventListener("click", () => setFrame(S.frame - 1));
  $("step-fwd").addEventListener("click", () => setFrame(S.frame + 1));
  $("prev-shot").addEventListener("click", () => stepShot(-1));
  $("next-shot").addEventListener("click", () => stepShot(1));
  // A focused button would also take space (on key up) as a click: keys belong to the replay.
  for (const b of document.querySelectorAll("#controls button")) b.addEventListener("click", () => b.blur());
  document.addEventListener("keyup", (e) => { if (e.key === " ") e.preventDefault(); });
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    const big = e.shiftKey ? 50 : 1;
    const si = SPEEDS.indexOf(S.speed);
    switch (e.key) {
      case " ": togglePlay(); break;
      case "ArrowRight": setFrame(S.frame + big); break;
      case "ArrowLeft": setFrame(S.frame - big); break;
      case "ArrowUp": setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, si + 1)]); break;
      case "ArrowDown": setSpeed(SPEEDS[Math.max(0, si - 1)]); break;
      case "n": stepShot(1); break;
      case "p": stepShot(-1); break;
      case "Home": setFrame(0); break;
      case "End": setFrame(N - 1); break;
      case "Escape": selectShot(null); break;
      case "z": S.zoom = !S.zoom; render(); break;
      default: return;
    }
    e.preventDefault();
  });

  // stamina and type on hover
  const tip = $("tip");
  canvas.addEventListener("mousemove", (e) => {
    const r = canvas.getBoundingClientRect();
    const mx = (e.clientX - r.left) * canvas.width / r.width / K + V.x0;
    const my = (e.clientY - r.top) * canvas.height / r.height / K + V.y0;
    let best = null, bestDist = PLAYER_R * 1.3;
    for (let k = 0; k < 22; k++) {
      const p = player(S.frame, k);
      const d = Math.hypot(p.x - mx, p.y - my);
      if (enabled(p) && d <= bestDist) { best = p; bestDist = d; }
    }
    const shot = S.shot === null ? null : SHOTS[S.shot];
    if (!best && shot && shot.view && S.frame >= shot.frame && S.frame <= (shot.outcome_frame ?? shot.frame) + 10) {
      const near = targetMarks(shot).find((m) => Math.hypot(m.x - mx, m.y - my) <= 0.5 || Math.hypot(m.score_x - mx, m.y - my) <= 0.5);
      if (near) {
        const f = shot.view.targets[near.index].features;
        const show = ["kick_speed", "goalie_reach_margin", "free_goal_fraction", "target_post_margin", "ball_cycles_to_goal_line"];
        tip.hidden = false;
        tip.textContent = `target ${near.index + 1}: y ${fmt(near.y, 2)}\nP(inside posts) ${fmt(near.p)}  score ${fmt(near.score)}` +
          `${near.kept ? "" : "  (dropped)"}${near.chosen ? "  (chosen)" : ""}\n` +
          show.map((n) => `${n} ${fmt(f[FEATURE_INDEX[n]], 2)}`).join("\n");
        tip.style.left = `${e.clientX - r.left + 14}px`;
        tip.style.top = `${e.clientY - r.top + 14}px`;
        return;
      }
    }
    if (!best) { tip.hidden = true; return; }
    tip.hidden = false;
    tip.textContent = `${DATA.teams[best.side === "l" ? 0 : 1]} ${best.unum}${isGoalie(best) ? " (goalie)" : ""}\n` +
      `stamina ${best.stamina}  type ${best.type}\n(${best.x.toFixed(2)}, ${best.y.toFixed(2)})  body ${best.body.toFixed(1)}°`;
    tip.style.left = `${e.clientX - r.left + 14}px`;
    tip.style.top = `${e.clientY - r.top + 14}px`;
  });
  canvas.addEventListener("mouseleave", () => { tip.hidden = true; });

  // ---- state for tests and scripts ------------------------------------------
  function state() {
    const i = S.frame;
    const players = [];
    for (let k = 0; k < 22; k++) {
      const p = player(i, k);
      players.push({ side: p.side, unum: p.unum, x: p.x, y: p.y, body: p.body, stamina: p.stamina,
                     enabled: enabled(p), goalie: isGoalie(p) });
    }
    const shot = S.shot === null ? null : SHOTS[S.shot];
    return {
      frame: i, frames: N, cycle: F.time[i], stoppage: F.stoppage[i], play_mode: DATA.play_modes[F.mode[i]],
      score: [F.score_l[i], F.score_r[i]], ball: { x: F.ball_x[i] / POS, y: F.ball_y[i] / POS }, players,
      playing: S.playing, speed: S.speed, selected_shot: S.shot, zoom: S.zoom,
      shot: shot && { cycle: shot.cycle, side: shot.side, unum: shot.unum, outcome: shot.outcome, frame: shot.frame,
                      score: shot.score, chosen: shot.view ? shot.view.chosen : null },
      targets: shot ? targetMarks(shot) : [],
      pitch_colour: PITCH_COLOUR, shots: SHOTS.length, model: DATA.model ? DATA.model.name : null,
    };
  }
  // Page (CSS pixel) coordinates of a pitch point in the current view, and the drawn player radius (m).
  function toScreen(x, y) {
    const r = canvas.getBoundingClientRect();
    return { x: r.left + sx(x) * r.width / canvas.width, y: r.top + sy(y) * r.height / canvas.height,
             pixels_per_metre: K * r.width / canvas.width, player_radius: PLAYER_R };
  }
  window.goalmineView = { state, setFrame, selectShot, setSpeed, togglePlay, toScreen, data: DATA };

  // ---- start: #cycle=N&shot=K (shot numbers from 1, as in the list) ------------
  buildShotList();
  const hash = new URLSearchParams(location.hash.replace(/^#/, ""));
  if (hash.has("shot")) selectShot(Number(hash.get("shot")) - 1);
  if (hash.has("cycle")) setFrame(frameOfCycle(Number(hash.get("cycle"))));
  if (hash.has("frame")) setFrame(Number(hash.get("frame")));
  if (hash.has("speed")) setSpeed(Number(hash.get("speed")));
  if (hash.get("zoom") === "1") S.zoom = true;
  showShotPanel();
  render();
})();
