// SPDX-License-Identifier: MIT
// The replay page. Everything is inline (no network, no external script); the program puts
// the trial's data where /*REPLAY_DATA*/ stands and a table row per s-bot where /*ROBOT_ROWS*/ does. On a successful first draw the page sets
// <body data-replay="ok">; an uncaught error sets data-replay="error" and shows the message,
// which is what the headless-Chromium test looks for.
#include "replay_template.hpp"

namespace swarmbot::hill_crossing {

const char* const replay_template = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>REPLAY_TITLE</title>
<style>
  body { font-family: sans-serif; margin: 10px; background: #f4f4f2; color: #222; }
  h1 { font-size: 16px; margin: 0 0 4px 0; }
  #info { font-size: 13px; margin-bottom: 6px; color: #444; }
  #controls { display: flex; align-items: center; gap: 10px; margin: 6px 0; font-size: 13px; }
  #scrub { flex: 1; }
  #time { font-variant-numeric: tabular-nums; min-width: 150px; }
  canvas { background: #fff; border: 1px solid #999; display: block; flex: none; }
  #error { color: #b00; font-weight: bold; }
  #legend { font-size: 12px; color: #555; margin-top: 4px; }
  #view { display: flex; align-items: flex-start; gap: 10px; }
  #robot-states { border-collapse: collapse; font-size: 12px; background: #fff; min-width: 220px; white-space: nowrap; }
  #robot-states th, #robot-states td { border: 1px solid #ccc; padding: 2px 6px; text-align: left; }
  #robot-states td:first-child { text-align: right; font-variant-numeric: tabular-nums; }
  .toppled { color: #b00; }
</style>
</head>
<body>
<h1>REPLAY_TITLE</h1>
<div id="info"></div>
<div id="controls">
  <button id="play" type="button">Pause</button>
  <label>speed <select id="speed">
    <option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1">1x</option>
    <option value="2">2x</option><option value="4" selected>4x</option><option value="8">8x</option>
    <option value="16">16x</option><option value="32">32x</option>
  </select></label>
  <input id="scrub" type="range" min="0" max="0" step="1" value="0">
  <span id="time"></span>
</div>
<div id="view">
<canvas id="arena" width="900" height="600"></canvas>
<table id="robot-states"><thead><tr><th>s-bot</th><th>state</th><th>toppled</th></tr></thead>
<tbody>/*ROBOT_ROWS*/</tbody></table>
</div>
<div id="legend">Ring dots: the 8 LED groups (grey = off). Dark bar: gripper direction. Orange line: a grip
(from the gripping s-bot to the gripped one). Number: the s-bot's index; its state is in the table beside the
arena (red: toppled). Shading: terrain height (darker = higher).
Dashed circle: target zone around the light; dashed rectangle: start zone. Open FILE.html#t=30 to start paused at 30 s.</div>
<div id="error"></div>
<script type="application/json" id="replay-data">/*REPLAY_DATA*/</script>
<script>
"use strict";
window.onerror = function (message) {
  document.body.setAttribute("data-replay", "error");
  document.getElementById("error").textContent = "replay error: " + message;
  return false;
};
(function () {
  const D = JSON.parse(document.getElementById("replay-data").textContent);
  const T = D.ticks, N = D.robots;
  const LED = ["#555555", "#e02020", "#20b040", "#2050e0"];

  // Undo the delta coding of each channel.
  function integrate(a) {
    const out = new Int32Array(a.length);
    let s = 0;
    for (let i = 0; i < a.length; ++i) { s += a[i]; out[i] = s; }
    return out;
  }
  const R = D.frames.map(function (f) {
    return { x: integrate(f.x), y: integrate(f.y), heading: integrate(f.heading), track: integrate(f.track),
             leds: integrate(f.leds), grips: integrate(f.grips), state: integrate(f.state) };
  });

  const canvas = document.getElementById("arena");
  const ctx = canvas.getContext("2d");
  const L = D.arena[0], W = D.arena[1];
  const margin = 10;
  const table = document.getElementById("robot-states");
  const scale = Math.min((Math.min(window.innerWidth, 1400) - 60 - table.offsetWidth - 2 * margin) / L,
                         (600 - 2 * margin) / W);
  canvas.width = Math.round(L * scale + 2 * margin);
  canvas.height = Math.round(W * scale + 2 * margin);
  function px(x) { return margin + x * scale; }
  function py(y) { return margin + (W - y) * scale; }

  // Terrain: decode the run-length grid once into an offscreen image.
  const terrain = document.createElement("canvas");
  (function () {
    const t = D.terrain;
    terrain.width = t.nx; terrain.height = t.ny;
    const tctx = terrain.getContext("2d");
    const img = tctx.createImageData(t.nx, t.ny);
    let k = 0;
    for (let r = 0; r + 1 < t.rle.length; r += 2) {
      const v = t.rle[r] / 100;
      for (let c = 0; c < t.rle[r + 1]; ++c, ++k) {
        const i = k % t.nx, j = t.ny - 1 - Math.floor(k / t.nx);  // row 0 is y = 0, drawn at the bottom
        const o = 4 * (j * t.nx + i);
        img.data[o] = Math.round(236 - 120 * v);
        img.data[o + 1] = Math.round(232 - 140 * v);
        img.data[o + 2] = Math.round(214 - 160 * v);
        img.data[o + 3] = 255;
      }
    }
    tctx.putImageData(img, 0, 0);
  })();

  const info = document.getElementById("info");
  const tr = D.trial;
  info.textContent = tr.strategy + ", " + tr.scenario + ", seed " + tr.seed + ", " + N + " s-bots: " +
    (tr.success ? "success at " + tr.completion_time_s.toFixed(1) + " s" : "failure (" + tr.failure + ")") +
    (D.terrain.max_height > 0 ? "; hill height " + (100 * D.terrain.max_height).toFixed(1) + " cm" : "; flat ground");

  function drawStatic() {
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(terrain, px(0), py(W), L * scale, W * scale);
    ctx.strokeStyle = "#333"; ctx.lineWidth = 2; ctx.setLineDash([]);
    ctx.strokeRect(px(0), py(W), L * scale, W * scale);
    const z = D.start_zone;
    ctx.setLineDash([6, 4]); ctx.lineWidth = 1; ctx.strokeStyle = "#666";
    ctx.strokeRect(px(z[0] - z[2] / 2), py(z[1] + z[3] / 2), z[2] * scale, z[3] * scale);
    // The target zone may reach past the walls: draw only its part inside the arena.
    ctx.save();
    ctx.beginPath(); ctx.rect(px(0), py(W), L * scale, W * scale); ctx.clip();
    ctx.beginPath();
    ctx.arc(px(D.light[0]), py(D.light[1]), D.target_radius * scale, 0, 2 * Math.PI);
    ctx.fillStyle = "rgba(255, 220, 0, 0.15)"; ctx.fill();
    ctx.strokeStyle = "#b09000"; ctx.stroke();
    ctx.restore();
    ctx.setLineDash([]);
    const g = ctx.createRadialGradient(px(D.light[0]), py(D.light[1]), 1, px(D.light[0]), py(D.light[1]), 18);
    g.addColorStop(0, "rgba(255, 230, 0, 1)"); g.addColorStop(1, "rgba(255, 230, 0, 0)");
    ctx.fillStyle = g;
    ctx.beginPath(); ctx.arc(px(D.light[0]), py(D.light[1]), 18, 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = "#c8a000";
    ctx.beginPath(); ctx.arc(px(D.light[0]), py(D.light[1]), 5, 0, 2 * Math.PI); ctx.fill();
  }

  function drawRobots(t) {
    const r = D.radius * scale;
    ctx.font = "11px sans-serif"; ctx.textAlign = "center";
    for (let i = 0; i < N; ++i) {
      const x = px(R[i].x[t] / 1000), y = py(R[i].y[t] / 1000);
      const h = R[i].heading[t] / 1000, th = h + R[i].track[t] / 1000;
      const toppled = (R[i].state[t] & 1) === 1;
      // Tracks (drawn in the tracks' heading), under the turret.
      ctx.save(); ctx.translate(x, y); ctx.rotate(-th);
      ctx.fillStyle = "#444";
      ctx.fillRect(-0.8 * r, -0.95 * r, 1.6 * r, 0.3 * r);
      ctx.fillRect(-0.8 * r, 0.65 * r, 1.6 * r, 0.3 * r);
      ctx.restore();
      // Turret ring.
      ctx.beginPath(); ctx.arc(x, y, r, 0, 2 * Math.PI);
      ctx.fillStyle = toppled ? "#f3c0c0" : "#dcdcdc"; ctx.fill();
      ctx.strokeStyle = "#222"; ctx.lineWidth = 1; ctx.stroke();
      // Gripper: a bar from the ring outwards along the turret heading.
      ctx.strokeStyle = "#111"; ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(x + Math.cos(h) * r * 0.6, y - Math.sin(h) * r * 0.6);
      ctx.lineTo(x + Math.cos(h) * (r + D.gripper_reach * scale), y - Math.sin(h) * (r + D.gripper_reach * scale));
      ctx.stroke();
      // LED groups, counter-clockwise from the gripper, 45 degrees apart.
      const leds = R[i].leds[t];
      for (let k = 0; k < 8; ++k) {
        const a = h + k * Math.PI / 4;
        ctx.beginPath();
        ctx.arc(x + Math.cos(a) * r * 0.78, y - Math.sin(a) * r * 0.78, Math.max(2, r * 0.16), 0, 2 * Math.PI);
        ctx.fillStyle = LED[(leds >> (2 * k)) & 3]; ctx.fill();
      }
      if (toppled) {
        ctx.strokeStyle = "#c00000"; ctx.lineWidth = 3;
        ctx.beginPath();
        ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r); ctx.moveTo(x + r, y - r); ctx.lineTo(x - r, y + r);
        ctx.stroke();
      }
    }
    // Connections on top of the bodies (the grip gap is a few mm): gripper s-bot to gripped s-bot.
    ctx.strokeStyle = "#ff8c00"; ctx.lineWidth = 3; ctx.lineCap = "round";
    for (let i = 0; i < N; ++i) {
      const g = R[i].grips[t];
      if (g < 0 || g >= N) continue;
      ctx.beginPath();
      ctx.moveTo(px(R[i].x[t] / 1000), py(R[i].y[t] / 1000));
      ctx.lineTo(px(R[g].x[t] / 1000), py(R[g].y[t] / 1000));
      ctx.stroke();
    }
    ctx.lineCap = "butt";
    // Indices last, inside their bodies (D.label: the C++ side sizes them so that the widest
    // index stays within D.label.disc of the radius); the states are in the table.
    const fontPx = D.label.font_per_radius * r;
    ctx.font = fontPx + "px sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "alphabetic";
    ctx.lineWidth = 3; ctx.strokeStyle = "#fff"; ctx.fillStyle = "#000";
    const lift = (D.label.ascent - D.label.descent) / 2 * fontPx;  // centres the box on the body
    for (let i = 0; i < N; ++i) {
      const x = px(R[i].x[t] / 1000), y = py(R[i].y[t] / 1000) + lift;
      ctx.strokeText(String(i), x, y);
      ctx.fillText(String(i), x, y);
    }
  }

  // The table beside the arena: each s-bot's state at tick t (cells written only on change).
  const stateCell = [], toppledCell = [];
  for (let i = 0; i < N; ++i) {
    stateCell.push(document.getElementById("robot-state-" + i));
    toppledCell.push(document.getElementById("robot-toppled-" + i));
    if (stateCell[i] === null || toppledCell[i] === null) throw new Error("no table row for s-bot " + i);
  }
  function updateTable(t) {
    for (let i = 0; i < N; ++i) {
      const name = D.states[R[i].state[t] >> 1] || "?";
      const toppled = (R[i].state[t] & 1) === 1 ? "yes" : "";
      if (stateCell[i].textContent !== name) stateCell[i].textContent = name;
      if (toppledCell[i].textContent !== toppled) toppledCell[i].textContent = toppled;
    }
  }

  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  const scrub = document.getElementById("scrub");
  const timeLabel = document.getElementById("time");
  scrub.max = String(Math.max(0, T - 1));
  let tick = 0, playing = T > 1, last = null;
  // FILE.html#t=12.5 opens paused at 12.5 s.
  const at = /t=([0-9.]+)/.exec(window.location.hash);
  if (at) { tick = Math.max(0, Math.min(T - 1, Math.round(Number(at[1]) / D.dt) - 1)); playing = false; }

  function draw() {
    drawStatic();
    if (T > 0) {
      drawRobots(Math.min(T - 1, Math.floor(tick)));
      updateTable(Math.min(T - 1, Math.floor(tick)));
    }
    const shown = T > 0 ? Math.min(T - 1, Math.floor(tick)) : 0;
    scrub.value = String(shown);
    timeLabel.textContent = "t = " + ((shown + 1) * D.dt).toFixed(1) + " s / " + (T * D.dt).toFixed(1) + " s";
  }
  function frame(now) {
    if (playing && last !== null) {
      tick += (now - last) / 1000 / D.dt * Number(speedSelect.value);
      if (tick >= T - 1) { tick = T - 1; playing = false; playButton.textContent = "Play"; }
    }
    last = now;
    draw();
    window.requestAnimationFrame(frame);
  }
  playButton.textContent = playing ? "Pause" : "Play";
  playButton.addEventListener("click", function () {
    if (!playing && tick >= T - 1) tick = 0;
    playing = !playing;
    playButton.textContent = playing ? "Pause" : "Play";
  });
  scrub.addEventListener("input", function () { tick = Number(scrub.value); });
  draw();
  document.body.setAttribute("data-replay", "ok");
  window.requestAnimationFrame(frame);
})();
</script>
</body>
</html>
)HTML";

}  // namespace swarmbot::hill_crossing
