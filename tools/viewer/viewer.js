// drogue view: the replay (inlined into template.html by `drogue view`; see view_page.h).
//
// data = { title, runs: [DrogueRun, DrogueRun?] }, a DrogueRun being (tools/drogue/view_data.h)
//   { label, lengthUnit, tensionUnit, geometry: {boosterLength, boosterDiameter},
//     t: [n], booster: {p: [3n], q: [4n]}, drogue: {p: [3n], q: [4n]},
//     attach: [3n], confluence: [3n], tens, sp, thee, frozen: [n], freezeWindows: [[t0, t1]] }
// in the inertial frame of the 1974 report (X downrange, Y crossrange, Z up) and the CSV's
// units; quaternions body -> inertial, scalar first. The first run is drawn solid, the second
// as a semi-transparent ghost. Between rows positions are interpolated linearly and
// attitudes by slerp; at a row's time the row itself is shown.
//
// For tests the page exposes window.drogueView = { time, setTime(t), bodies, ghostBodies,
// freezeWindows, attitudeDivergence(i), tMin, tMax, ready }.

function startViewer(THREE, data) {
  const runs = data.runs;
  const main = runs[0];
  const ghost = runs.length > 1 ? runs[1] : null;
  const tMin = main.t[0];
  const tMax = main.t[main.t.length - 1];
  const num = (v) => (v === null || v === undefined || !Number.isFinite(v) ? 0 : v);

  // Row bracket of t: i with t[i] <= t < t[i+1] (clamped), and the fraction between them.
  function bracket(run, t) {
    const ts = run.t;
    const n = ts.length;
    if (t <= ts[0]) return [0, 0];
    if (t >= ts[n - 1]) return [n - 1, 0];
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid;
    }
    const span = ts[lo + 1] - ts[lo];
    return [lo, span > 0 ? (t - ts[lo]) / span : 0];
  }
  function scalarAt(run, key, b) {
    const [i, f] = b;
    const a = num(run[key][i]);
    if (f === 0) return a;
    return a + f * (num(run[key][i + 1]) - a);
  }
  function vecAt(flat, b) {
    const [i, f] = b;
    const out = [];
    for (let k = 0; k < 3; ++k) {
      const a = num(flat[3 * i + k]);
      out.push(f === 0 ? a : a + f * (num(flat[3 * (i + 1) + k]) - a));
    }
    return out;
  }
  function quatAt(flat, b) {
    const [i, f] = b;
    const q = (j) => new THREE.Quaternion(num(flat[4 * j + 1]), num(flat[4 * j + 2]),
                                          num(flat[4 * j + 3]), num(flat[4 * j]));
    const qa = q(i);
    return f === 0 ? qa : qa.slerp(q(i + 1), f);
  }

  // Attitude divergence of the main run's booster from the ghost's at each main row [deg]:
  // the angle of the relative rotation, 2 atan2(|v|, |w|) of q_main⁻¹ q_ghost (as drogue
  // compare measures it; atan2 keeps small angles that acos would lose).
  if (ghost) {
    const ghostEnd = ghost.t[ghost.t.length - 1];
    const kTimeSlack = 1e-9;  // [s] row times printed to 10 digits
    main.attitudeDivergence = main.t.map((t, i) => {
      if (t > ghostEnd + kTimeSlack || t < ghost.t[0] - kTimeSlack) return NaN;  // no ghost
      const qm = quatAt(main.booster.q, [i, 0]);
      const qg = quatAt(ghost.booster.q, bracket(ghost, t));
      const r = qm.clone().invert().multiply(qg);
      return 2 * Math.atan2(Math.hypot(r.x, r.y, r.z), Math.abs(r.w)) * 180 / Math.PI;
    });
  }

  // --- scene -------------------------------------------------------------------------------
  const container = document.getElementById('scene');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1d2230);
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(0.3, -0.5, 1.0);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1e6);
  camera.up.set(0, 0, 1);  // Z up, as the 1974 inertial frame

  const ghostAlpha = 0.35;
  function material(color, isGhost, extra = {}) {
    // Lambert: shaded enough to read a cylinder's attitude, and its shader compiles fast in
    // a software renderer (headless Chromium's SwiftShader) too.
    return new THREE.MeshLambertMaterial(Object.assign({
      color,
      transparent: isGhost, opacity: isGhost ? ghostAlpha : 1, depthWrite: !isGhost,
      // Where the runs agree the ghost lies on the solid body: pushed back, it does not speckle.
      polygonOffset: isGhost, polygonOffsetFactor: 2, polygonOffsetUnits: 2,
    }, extra));
  }

  // One run's objects: booster (cylinder along body x, a nose cone at +x), canopy
  // (hemisphere of diameter sqrt(4 SP / pi), its dome away from the confluence point, the
  // suspension-line cone to the confluence point), tether line.
  function makeBodies(run, isGhost) {
    const g = run.geometry;
    const length = g.boosterLength;
    const radius = 0.5 * g.boosterDiameter;
    const booster = new THREE.Group();
    const body = new THREE.CylinderGeometry(radius, radius, length, 32);
    body.rotateZ(-Math.PI / 2);  // three's cylinder axis is y; the booster's is body x
    booster.add(new THREE.Mesh(body, material(isGhost ? 0x88aaff : 0xd8d8d8, isGhost)));
    const nose = new THREE.ConeGeometry(radius, 2 * radius, 32);
    nose.rotateZ(-Math.PI / 2);
    nose.translate(0.5 * length + radius, 0, 0);
    booster.add(new THREE.Mesh(nose, material(isGhost ? 0x88aaff : 0xcc4433, isGhost)));
    scene.add(booster);

    const drogue = new THREE.Group();
    const domeGeometry = new THREE.SphereGeometry(1, 32, 12, 0, 2 * Math.PI, 0, Math.PI / 2);
    domeGeometry.rotateZ(Math.PI / 2);  // dome toward -X_pb (the confluence point is at +X_pb)
    const dome = new THREE.Mesh(domeGeometry, material(isGhost ? 0x88aaff : 0xff7f2a, isGhost,
                                                       { side: THREE.DoubleSide }));
    drogue.add(dome);
    const coneGeometry = new THREE.ConeGeometry(1, 1, 24, 1, true);
    coneGeometry.translate(0, 0.5, 0);
    coneGeometry.rotateZ(-Math.PI / 2);  // base circle at x = 0, apex at x = 1
    const lines = new THREE.Mesh(coneGeometry, new THREE.MeshBasicMaterial({
      color: 0xbbbbbb, wireframe: true, transparent: true, opacity: isGhost ? 0.15 : 0.35 }));
    drogue.add(lines);
    scene.add(drogue);

    const tetherGeometry = new THREE.BufferGeometry();
    tetherGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
    const tetherMaterial = new THREE.LineBasicMaterial({
      color: 0x888888, transparent: isGhost, opacity: isGhost ? 0.5 : 1 });
    const tether = new THREE.Line(tetherGeometry, tetherMaterial);
    tether.frustumCulled = false;
    scene.add(tether);
    const maxTens = Math.max(1e-30, ...run.tens.map(num));
    return { run, booster, drogue, dome, lines, tether, tetherMaterial, maxTens };
  }

  // Positions are drawn relative to an origin near the run's start: the altitudes (~1e4 ft)
  // would cost the float32 vertex precision its last digits otherwise.
  const origin = new THREE.Vector3(...main.booster.p.slice(0, 3).map(num));
  const rel = (p) => new THREE.Vector3(p[0] - origin.x, p[1] - origin.y, p[2] - origin.z);

  const drawn = [makeBodies(main, false)];
  if (ghost) drawn.push(makeBodies(ghost, true));
  const slackColor = new THREE.Color(0x888888);
  const lowColor = new THREE.Color(0xffe066);
  const highColor = new THREE.Color(0xff2020);

  function place(d, t) {
    const b = bracket(d.run, t);
    const pB = vecAt(d.run.booster.p, b);
    const pP = vecAt(d.run.drogue.p, b);
    d.booster.position.copy(rel(pB));
    d.booster.quaternion.copy(quatAt(d.run.booster.q, b));
    d.drogue.position.copy(rel(pP));
    d.drogue.quaternion.copy(quatAt(d.run.drogue.q, b));
    const r = Math.sqrt(Math.max(0, scalarAt(d.run, 'sp', b)) / Math.PI);
    const s = Math.max(r, 1e-6);
    d.dome.scale.set(s, s, s);
    d.dome.visible = r > 0;
    const a = rel(vecAt(d.run.attach, b));
    const c = rel(vecAt(d.run.confluence, b));
    const ap = c.distanceTo(d.drogue.position);
    d.lines.scale.set(Math.max(ap, 1e-6), s, s);
    d.lines.visible = r > 0 && ap > 0;
    const pos = d.tether.geometry.attributes.position;
    pos.setXYZ(0, a.x, a.y, a.z);
    pos.setXYZ(1, c.x, c.y, c.z);
    pos.needsUpdate = true;
    const tens = scalarAt(d.run, 'tens', b);
    if (tens > 0) {
      d.tetherMaterial.color.copy(lowColor).lerp(highColor, Math.min(1, tens / d.maxTens));
    } else {
      d.tetherMaterial.color.copy(slackColor);
    }
    return { booster: { x: pB[0], y: pB[1], z: pB[2] }, drogue: { x: pP[0], y: pP[1], z: pP[2] },
             tens, thee: scalarAt(d.run, 'thee', b), frozen: num(d.run.frozen[b[0]]) };
  }

  // --- camera: orbit by dragging, zoom by the wheel; follows the bodies or stays ------------
  const p0 = vecAt(main.booster.p, [0, 0]);
  const q0 = vecAt(main.drogue.p, [0, 0]);
  const separation = Math.hypot(p0[0] - q0[0], p0[1] - q0[1], p0[2] - q0[2]);
  const orbit = { azimuth: -0.9, elevation: 0.35,
                  distance: 2.2 * Math.max(separation, main.geometry.boosterLength, 1) };
  const target = new THREE.Vector3();
  const follow = document.getElementById('follow');
  function aimCamera(centre) {
    if (follow.checked) target.copy(centre);
    const ce = Math.cos(orbit.elevation);
    camera.position.set(target.x + orbit.distance * ce * Math.cos(orbit.azimuth),
                        target.y + orbit.distance * ce * Math.sin(orbit.azimuth),
                        target.z + orbit.distance * Math.sin(orbit.elevation));
    camera.lookAt(target);
  }
  let drag = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { drag = [e.clientX, e.clientY]; });
  window.addEventListener('pointerup', () => { drag = null; });
  window.addEventListener('pointermove', (e) => {
    if (!drag) return;
    orbit.azimuth -= 0.01 * (e.clientX - drag[0]);
    orbit.elevation = Math.max(-1.5, Math.min(1.5, orbit.elevation + 0.01 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY];
    update(state.time);
  });
  renderer.domElement.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.distance *= Math.exp(0.001 * e.deltaY);
    update(state.time);
  }, { passive: false });

  // --- plots: TENS and THEE against T, freeze windows shaded, a cursor at the time ----------
  const plots = [
    { canvas: document.getElementById('plot-tens'), key: 'tens',
      title: `TENS [${main.tensionUnit}]` },
    { canvas: document.getElementById('plot-thee'), key: 'thee', title: 'THEE [deg]' },
  ];
  const divergenceCanvas = document.getElementById('plot-div');
  if (ghost) {
    plots.push({ canvas: divergenceCanvas, key: 'attitudeDivergence',
                 title: 'attitude divergence [deg]' });
  } else {
    divergenceCanvas.style.display = 'none';
  }
  const plotPad = { l: 46, r: 6, t: 14, b: 14 };
  function drawPlotBase(p) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(p.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(p.canvas.clientHeight * dpr));
    p.canvas.width = w;
    p.canvas.height = h;
    p.base = document.createElement('canvas');
    p.base.width = w;
    p.base.height = h;
    const g = p.base.getContext('2d');
    g.scale(dpr, dpr);
    const cw = w / dpr, ch = h / dpr;
    let lo = Infinity, hi = -Infinity;
    const drawn = runs.filter((run) => run[p.key]);  // the divergence: the main run only
    for (const run of drawn) for (const v of run[p.key]) {
      if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    }
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    const x = (t) => plotPad.l + (t - tMin) / (tMax - tMin || 1) * (cw - plotPad.l - plotPad.r);
    const y = (v) => ch - plotPad.b - (v - lo) / (hi - lo) * (ch - plotPad.t - plotPad.b);
    p.x = x;
    g.fillStyle = 'rgba(224,160,48,0.25)';
    for (const [t0, t1] of main.freezeWindows) {
      g.fillRect(x(t0), plotPad.t, Math.max(1, x(t1) - x(t0)), ch - plotPad.t - plotPad.b);
    }
    g.strokeStyle = '#445';
    g.strokeRect(plotPad.l, plotPad.t, cw - plotPad.l - plotPad.r, ch - plotPad.t - plotPad.b);
    drawn.forEach((run, k) => {
      g.strokeStyle = k === 0 ? '#e8e8e8' : 'rgba(136,170,255,0.8)';
      g.setLineDash(k === 0 ? [] : [4, 3]);
      g.beginPath();
      run.t.forEach((t, i) => {
        const v = run[p.key][i];
        if (!Number.isFinite(v)) return;
        if (i === 0) g.moveTo(x(t), y(v)); else g.lineTo(x(t), y(v));
      });
      g.stroke();
    });
    g.setLineDash([]);
    g.fillStyle = '#aab';
    g.font = '11px sans-serif';
    const legend = drawn.length > 1 ? `  — ${main.label}, - - ${ghost.label}`
                                    : (ghost ? `  ${main.label} vs ${ghost.label}` : '');
    g.fillText(p.title + legend, plotPad.l + 4, 11);
    g.fillText(hi.toPrecision(4), 2, plotPad.t + 8);
    g.fillText(lo.toPrecision(4), 2, ch - plotPad.b);
    g.fillText(`${tMin.toFixed(2)} s`, plotPad.l, ch - 2);
    g.fillText(`${tMax.toFixed(2)} s`, cw - plotPad.r - 40, ch - 2);
  }
  function drawPlot(p, t) {
    if (!p.base) drawPlotBase(p);
    const g = p.canvas.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, p.canvas.width, p.canvas.height);
    g.drawImage(p.base, 0, 0);
    const dpr = window.devicePixelRatio || 1;
    g.scale(dpr, dpr);
    g.strokeStyle = '#ff5050';
    g.beginPath();
    g.moveTo(p.x(t), plotPad.t);
    g.lineTo(p.x(t), p.canvas.height / dpr - plotPad.b);
    g.stroke();
  }

  // --- timeline: the slider and the freeze windows under it --------------------------------
  const slider = document.getElementById('slider');
  const timeline = document.getElementById('timeline');
  for (const [t0, t1] of main.freezeWindows) {
    const mark = document.createElement('div');
    mark.className = 'freeze-mark';
    mark.style.left = `${(100 * (t0 - tMin)) / (tMax - tMin || 1)}%`;
    mark.style.width = `${(100 * (t1 - t0)) / (tMax - tMin || 1)}%`;
    mark.title = `frozen ${t0} – ${t1} s`;
    mark.dataset.t0 = t0;
    mark.dataset.t1 = t1;
    timeline.appendChild(mark);
  }
  const clock = document.getElementById('clock');
  const hud = document.getElementById('hud');
  const hudElement = (tag, style) => {
    const e = document.createElement(tag);
    if (style) e.style.cssText = style;
    hud.appendChild(e);
    return e;
  };
  const hudTitle = hudElement('b');
  const hudLine1 = hudElement('span');
  hudElement('br');
  const hudLine2 = hudElement('span');
  const hudFrozen = hudElement('span', 'color:#e0a030');
  hudFrozen.textContent = ' FROZEN';
  hudElement('br');
  const hudLine3 = hudElement('span');

  const state = { time: tMin, playing: false, speed: 1, bodies: null, ghostBodies: null };
  function update(t) {
    state.time = Math.min(tMax, Math.max(tMin, t));
    const now = drawn.map((d) => place(d, state.time));
    Object.assign(view.bodies.booster, now[0].booster);
    Object.assign(view.bodies.drogue, now[0].drogue);
    if (ghost) {
      Object.assign(view.ghostBodies.booster, now[1].booster);
      Object.assign(view.ghostBodies.drogue, now[1].drogue);
    }
    const centre = drawn[0].booster.position.clone().lerp(drawn[0].drogue.position, 0.5);
    aimCamera(centre);
    renderer.render(scene, camera);
    slider.value = String(Math.round((1000 * (state.time - tMin)) / (tMax - tMin || 1)));
    clock.textContent = `T = ${state.time.toFixed(3)} s`;
    const m = now[0];
    // Names and units come from files: set as text, never parsed as HTML.
    hudTitle.textContent = data.title;
    hudLine1.textContent = ` — ${main.label}` +
      (ghost ? ` (solid), ${ghost.label} (ghost)` : '');
    hudLine2.textContent = `TENS = ${m.tens.toFixed(0)} ${main.tensionUnit}, ` +
      `THEE = ${m.thee.toFixed(2)} deg`;
    hudFrozen.style.display = m.frozen === 1 ? '' : 'none';
    hudLine3.textContent = `lengths in ${main.lengthUnit}; attitude from ${main.attitudeFrom}` +
      (main.geometry.fromCase ? '' : '; no case given: default geometry');
    for (const p of plots) drawPlot(p, state.time);
  }

  function resize() {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    for (const p of plots) p.base = null;
    update(state.time);
  }

  slider.addEventListener('input', () => {
    update(tMin + (Number(slider.value) / 1000) * (tMax - tMin));
  });
  document.getElementById('speed').addEventListener('change', (e) => {
    state.speed = Number(e.target.value);
  });
  follow.addEventListener('change', () => update(state.time));
  const playButton = document.getElementById('play');
  let last = null;
  function tick(now) {
    if (!state.playing) return;
    if (last !== null) {
      const t = state.time + ((now - last) / 1000) * state.speed;
      update(t);
      if (t >= tMax) { state.playing = false; playButton.textContent = 'play'; }
    }
    last = now;
    if (state.playing) requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', () => {
    state.playing = !state.playing;
    playButton.textContent = state.playing ? 'pause' : 'play';
    if (state.playing) {
      if (state.time >= tMax) state.time = tMin;
      last = null;
      requestAnimationFrame(tick);
    }
  });

  const view = {
    get time() { return state.time; },
    setTime(t) { update(Number(t)); return state.time; },
    bodies: { booster: { x: 0, y: 0, z: 0 }, drogue: { x: 0, y: 0, z: 0 } },
    ghostBodies: ghost ? { booster: { x: 0, y: 0, z: 0 }, drogue: { x: 0, y: 0, z: 0 } } : null,
    freezeWindows: main.freezeWindows.map((w) => [w[0], w[1]]),
    /// The plotted attitude divergence [deg] at the main run's row i (null without a ghost).
    attitudeDivergence: (i) => (ghost ? main.attitudeDivergence[i] : null),  // NaN: no ghost there
    tMin, tMax,
    ready: false,
  };
  window.drogueView = view;
  window.addEventListener('resize', resize);
  resize();
  view.ready = true;
}
