// The plan page's viewer (three.js r111, global THREE): draws the data of
// <script id="plan-data"> (examples/benchmark_harness/html_view.hpp writes it) and
// follows a time slider. Frame and units are the scene file's: metres, z up.
// The URL (its fragment, else its query) sets the start: t=1.5 (seconds,
// paused there), semantics=strict|as_executed, fresh=0 (hide the fresh
// grasps), camera=x,y,z and target=x,y,z (metres, scene frame: where the
// camera is and what it looks at), contacts=planning|fresh|all|none|pI|fJ
// (whose contact points are drawn: pI planning particle I, fJ fresh grasp J).
// A bad value is named in #message and the default is kept. The "link" button
// writes the current time, camera and choices into the URL.
// #status reports to a headless browser: data-status "ok" once drawn, the
// particles and contact points drawn, the camera's position and target, the
// cloud's box on the screen and the time the page took from navigation to
// its first frame.
(function () {
  'use strict';

  var data = JSON.parse(document.getElementById('plan-data').textContent);
  var POS = data.position_unit_m;
  var QUAT = data.quaternion_unit;
  var NORMAL = data.normal_unit;
  var FORCE = data.force_unit_N;
  var COLORS = {
    environment: 0x8d99ae, part: 0x2b6cb0, goal: 0x2f9e44, path: 0xe8590c,
    success: 0x2f9e44, 'over-limit': 0xd62828, 'outside-goal': 0xf08c00, 'out-of-bounds': 0x7048e8,
    contact: 0xc2255c
  };
  var OUTCOME_TEXT = {
    success: 'success: in the goal at rest',
    'over-limit': 'removed at the wrench limit (left there)',
    'outside-goal': 'ended outside the goal',
    'out-of-bounds': 'stopped where the set point left the bounds'
  };

  // --- what the data hold ---------------------------------------------------
  var samples = data.set_point.length;
  var rate = data.rate_hz;
  var duration = (samples - 1) / rate;
  var lastTime = data.planning.poses.length > 0 ? (data.planning.poses.length - 1) / rate : 0;
  duration = Math.max(duration, lastTime);
  function sampleAt(cloudPoses, t) {
    return Math.max(0, Math.min(cloudPoses.length - 1, Math.round(t * rate)));
  }
  function readPose(flat, offset) {
    return {
      p: new THREE.Vector3(flat[offset] * POS, flat[offset + 1] * POS, flat[offset + 2] * POS),
      q: new THREE.Quaternion(flat[offset + 4] * QUAT, flat[offset + 5] * QUAT, flat[offset + 6] * QUAT,
                              flat[offset + 3] * QUAT).normalize()
    };
  }
  function exactPose(pose) {
    var p = pose.position_m, q = pose.quaternion_wxyz;
    return { p: new THREE.Vector3(p[0], p[1], p[2]), q: new THREE.Quaternion(q[1], q[2], q[3], q[0]) };
  }
  function place(object, pose) {
    object.position.copy(pose.p);
    object.quaternion.copy(pose.q);
  }

  // --- geometry: boxes and meshes as the scene file has them -------------------
  function shapeGeometry(shape) {
    var geometry;
    if (shape.box) {
      var h = shape.box.half_extents_m;
      geometry = new THREE.BoxBufferGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
      var pose = exactPose(shape.box.pose);
      geometry.applyMatrix(new THREE.Matrix4().compose(pose.p, pose.q, new THREE.Vector3(1, 1, 1)));
    } else {
      geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(shape.mesh.positions_m, 3));
      geometry.setIndex(shape.mesh.triangles);
      geometry.computeVertexNormals();
    }
    return geometry;
  }
  var partGeometries = data.part.map(shapeGeometry);
  var partEdges = partGeometries.map(function (g) { return new THREE.EdgesGeometry(g, 20); });

  // A copy of the part: translucent faces (optional) and its edges.
  function makePart(color, faceOpacity, edgeOpacity) {
    var group = new THREE.Group();
    if (faceOpacity > 0) {
      var faces = new THREE.MeshLambertMaterial({ color: color, transparent: true, opacity: faceOpacity, depthWrite: false });
      partGeometries.forEach(function (g) { group.add(new THREE.Mesh(g, faces)); });
    }
    var lines = new THREE.LineBasicMaterial({ color: color, transparent: edgeOpacity < 1, opacity: edgeOpacity });
    partEdges.forEach(function (g) { group.add(new THREE.LineSegments(g, lines)); });
    return group;
  }

  // --- scene ---------------------------------------------------------------------
  var container = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7);
  container.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 0.65));
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(0.4, -1, 1.2);
  scene.add(sun);

  var environment = new THREE.Group();
  var envFaces = new THREE.MeshLambertMaterial({ color: COLORS.environment, transparent: true, opacity: 0.35, depthWrite: false });
  var envLines = new THREE.LineBasicMaterial({ color: 0x404855 });
  data.environment.forEach(function (shape) {
    var g = shapeGeometry(shape);
    environment.add(new THREE.Mesh(g, envFaces));
    environment.add(new THREE.LineSegments(new THREE.EdgesGeometry(g, 20), envLines));
  });
  scene.add(environment);

  var goalGhost = makePart(COLORS.goal, 0.15, 0.9);
  place(goalGhost, exactPose(data.goal.pose));
  scene.add(goalGhost);

  var pathPoints = data.set_point.map(function (flat) { return readPose(flat, 0).p; });
  var path = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pathPoints),
                            new THREE.LineBasicMaterial({ color: COLORS.path }));
  scene.add(path);

  // The size of things: the part's extent sets the frame's and the camera's scale.
  var partBox = new THREE.Box3();
  partGeometries.forEach(function (g) { g.computeBoundingBox(); partBox.union(g.boundingBox); });
  var partSize = partBox.getSize(new THREE.Vector3()).length();
  var setPointFrame = new THREE.AxesHelper(0.6 * partSize);
  setPointFrame.material.depthTest = false;
  setPointFrame.renderOrder = 2;
  scene.add(setPointFrame);

  function makeCloud(cloud, colorOf, faceOpacity, name) {
    var parts = [];
    for (var i = 0; i < cloud.count; ++i) {
      var part = makePart(colorOf(i), faceOpacity, 0.95);
      part.name = name;
      scene.add(part);
      parts.push(part);
    }
    return parts;
  }
  var planning = makeCloud(data.planning, function () { return COLORS.part; }, 0.3, 'planning-particle');
  var fresh = data.fresh ? makeCloud(data.fresh, function () { return COLORS.success; }, 0, 'fresh-grasp') : [];

  // Contact points: a sphere at each and an arrow along its normal force
  // that grows with the force (0.6 of the part's size at the wrench limit),
  // from a pool that grows to the most ever shown at once. They are drawn
  // last and through everything: a contact is where surfaces meet, so it is
  // always half hidden.
  var contactGroup = new THREE.Group();
  scene.add(contactGroup);
  var contactSphere = new THREE.SphereBufferGeometry(0.012 * partSize, 12, 8);
  function onTop(object) {
    object.material.depthTest = false;
    object.material.transparent = true;
    object.renderOrder = 10;
    return object;
  }
  var contactPool = [];
  function contactMarker(n) {
    while (contactPool.length <= n) {
      var marker = new THREE.Group();
      marker.add(onTop(new THREE.Mesh(contactSphere, new THREE.MeshBasicMaterial({ color: COLORS.contact }))));
      var arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, COLORS.contact);
      onTop(arrow.line);
      onTop(arrow.cone);
      marker.add(arrow);
      marker.arrow = arrow;
      contactGroup.add(marker);
      contactPool.push(marker);
    }
    return contactPool[n];
  }
  function arrowLength(forceN) {
    return partSize * (0.04 + 0.6 * Math.min(1, forceN / Math.max(1e-9, data.limits.max_force_N)));
  }
  // Draws particle i's contacts of sample k of `cloud` from marker `used` on;
  // returns the markers used.
  function drawContacts(cloud, k, i, used) {
    var flat = cloud.contacts ? cloud.contacts[k] : null;
    if (!flat) return used;
    for (var at = 0; at + 7 < flat.length; at += 8) {
      if (flat[at] !== i) continue;
      var marker = contactMarker(used++);
      marker.visible = true;
      marker.position.set(flat[at + 1] * POS, flat[at + 2] * POS, flat[at + 3] * POS);
      var force = flat[at + 7] * FORCE;
      var normal = new THREE.Vector3(flat[at + 4], flat[at + 5], flat[at + 6]).multiplyScalar(NORMAL).normalize();
      var length = arrowLength(force);
      marker.arrow.setDirection(normal);
      marker.arrow.setLength(length, Math.min(0.2 * length, 0.1 * partSize), Math.min(0.06 * length, 0.03 * partSize));
      marker.forceN = force;
    }
    return used;
  }

  // A grid under everything, 10 mm cells, in the x-y plane (z up).
  var world = new THREE.Box3().setFromObject(environment);
  world.expandByPoint(new THREE.Box3().setFromPoints(pathPoints).min);
  world.expandByPoint(new THREE.Box3().setFromPoints(pathPoints).max);
  var worldSize = world.getSize(new THREE.Vector3());
  var cells = Math.max(4, Math.ceil(Math.max(worldSize.x, worldSize.y) / 0.01) + 2);
  var grid = new THREE.GridHelper(cells * 0.01, cells, 0xb0b6c0, 0xd5d9df);
  grid.rotation.x = Math.PI / 2;
  var worldCenter = world.getCenter(new THREE.Vector3());
  grid.position.set(worldCenter.x, worldCenter.y, world.min.z - 1e-4);
  scene.add(grid);

  // The camera looks at where the part moves (path and goal), from the front
  // (-y: the plane of the 3-DoF scenes), a little from above and the side.
  var focus = new THREE.Box3().setFromPoints(pathPoints);
  focus.expandByScalar(0.5 * partSize);  // the part around its set point
  focus.expandByObject(goalGhost);
  var focusCenter = focus.getCenter(new THREE.Vector3());
  var focusRadius = Math.max(focus.getSize(new THREE.Vector3()).length(), 2 * partSize);
  var camera = new THREE.PerspectiveCamera(35, 1, focusRadius / 100, focusRadius * 100);
  camera.up.set(0, 0, 1);
  camera.position.copy(focusCenter).add(new THREE.Vector3(0.25, -1, 0.3).normalize().multiplyScalar(2.0 * focusRadius));
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(focusCenter);
  controls.update();
  controls.addEventListener('change', render);

  // --- panels ------------------------------------------------------------------
  function text(s) { return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;'); }
  var m = data.metadata;
  // A plan whose set point leaves the bounds is shown up to that segment.
  function leftBounds(cloud, what) {
    if (!cloud || cloud.left_bounds_segment === null || cloud.left_bounds_segment === undefined) return '';
    return what + ': the set point leaves the bounds in segment ' + cloud.left_bounds_segment + ', shown up to there. ';
  }
  function percent(x) { return (100 * Number(x)).toFixed(1) + ' %'; }
  var rows = [
    ['scene', m.scene + ', ' + m.planner + ', N = ' + m.particles + ', seed ' + m.seed],
    ['physics', 'planned on ' + m.backend + ', shown on ' + m.replayed_on],
    ['plan', (m.cost ? 'cost ' + Number(m.cost).toFixed(4) + ' J (spring work + time), ' : '') +
             (m.duration_s ? Number(m.duration_s).toFixed(2) + ' s' : '')],
    ['success', m.rollout_success !== undefined ? percent(m.rollout_success) + ' of its evaluation (strict)' : ''],
    ['fresh', data.fresh ? m.fresh_grasps + ' grasps: ' + m.fresh_success_strict + ' succeed strict, ' +
                           m.fresh_success_as_executed + ' as executed' : ''],
    ['bounds', leftBounds(data.planning, 'planning') + leftBounds(data.fresh, 'fresh grasps')]
  ];
  document.getElementById('meta').innerHTML = '<table>' + rows.filter(function (r) { return r[1] !== ''; })
    .map(function (r) { return '<tr><td>' + text(r[0]) + '</td><td>' + text(r[1]) + '</td></tr>'; }).join('') + '</table>';

  function swatch(color, label, hollow) {
    var hex = '#' + ('000000' + color.toString(16)).slice(-6);
    return '<div><span class="swatch" style="' + (hollow ? 'border-color:' + hex + ';border-width:2px' : 'background:' + hex) +
      '"></span>' + text(label) + '</div>';
  }
  document.getElementById('legend').innerHTML = [
    swatch(COLORS.part, 'planning particle'),
    swatch(COLORS.goal, 'goal pose (ghost)', true),
    swatch(COLORS.path, 'set-point path, axes: set point'),
    swatch(COLORS.environment, 'environment'),
    data.fresh ? swatch(COLORS.success, 'fresh: ' + OUTCOME_TEXT.success, true) : '',
    data.fresh ? swatch(COLORS['over-limit'], 'fresh: ' + OUTCOME_TEXT['over-limit'], true) : '',
    data.fresh ? swatch(COLORS['outside-goal'], 'fresh: ' + OUTCOME_TEXT['outside-goal'], true) : '',
    data.fresh && leftBounds(data.fresh, 'fresh') !== '' ?
      swatch(COLORS['out-of-bounds'], 'fresh: ' + OUTCOME_TEXT['out-of-bounds'], true) : '',
    data.planning.contacts ? swatch(COLORS.contact, 'contact point; arrow: normal force (0.6 part size at ' +
                                    data.limits.max_force_N + ' N)') : '',
    '<div>metres, scene frame, z up; grid 10 mm</div>'
  ].join('');

  // The plot: mean |f| of the impedance wrench (N) and the spring work (J)
  // of the planning particles over time, with a cursor at the slider's time.
  var plot = document.getElementById('plot');
  var plotContext = plot.getContext('2d');
  function drawPlot(t) {
    var w = plot.width, h = plot.height, left = 34, right = 40, top = 16, bottom = 22;
    var force = data.planning.mean_force_N, work = data.planning.spring_work_J;
    var maxForce = Math.max(1e-9, Math.max.apply(null, force.concat([data.limits.max_force_N * 0.1])));
    var maxWork = Math.max(1e-9, Math.max.apply(null, work));
    var c = plotContext;
    c.clearRect(0, 0, w, h);
    c.font = '10px sans-serif';
    c.strokeStyle = '#999';
    c.strokeRect(left, top, w - left - right, h - top - bottom);
    function curve(values, max, color) {
      c.strokeStyle = color;
      c.beginPath();
      for (var k = 0; k < values.length; ++k) {
        var x = left + (w - left - right) * (k / rate) / Math.max(duration, 1e-9);
        var y = h - bottom - (h - top - bottom) * values[k] / max;
        if (k === 0) c.moveTo(x, y); else c.lineTo(x, y);
      }
      c.stroke();
    }
    curve(force, maxForce, '#1c7ed6');
    curve(work, maxWork, '#e8590c');
    c.fillStyle = '#1c7ed6';
    c.fillText('mean |f| [N]', left, 11);
    c.fillText(maxForce.toFixed(1), 2, top + 8);
    c.fillText('0', 2, h - bottom);
    c.fillStyle = '#e8590c';
    c.fillText('spring work [J]', w - right - 70, 11);
    c.fillText(maxWork.toPrecision(2), w - right + 3, top + 8);
    c.fillStyle = '#444';
    c.fillText('0', left, h - 8);
    c.fillText(duration.toFixed(2) + ' s', w - right - 26, h - 8);
    c.fillText('time', (w - left - right) / 2 + left - 10, h - 8);
    var cx = left + (w - left - right) * t / Math.max(duration, 1e-9);
    c.strokeStyle = '#222';
    c.beginPath();
    c.moveTo(cx, top);
    c.lineTo(cx, h - bottom);
    c.stroke();
  }

  // --- time ----------------------------------------------------------------------
  var slider = document.getElementById('slider');
  var playButton = document.getElementById('play');
  var speed = document.getElementById('speed');
  var semantics = document.getElementById('semantics');
  var showPlanning = document.getElementById('show-planning');
  var showFresh = document.getElementById('show-fresh');
  slider.max = String(samples - 1);
  var time = 0;
  var playing = false;
  var lastFrame = null;

  // Places the cloud's parts at time t; returns the sample each drawn part
  // is shown at, by part (null: not drawn).
  function showCloud(parts, cloud, t, visible, outcomes) {
    var k = sampleAt(cloud.poses, t);
    var shownAt = [];
    for (var i = 0; i < parts.length; ++i) {
      var removed = cloud.removed_at[i];
      var strictRemoval = outcomes && outcomes[i] === 'over-limit';
      var gone = removed !== null && k >= removed && (!outcomes || strictRemoval);
      // A fresh grasp removed in the strict reading stays where it was removed.
      var at = gone && strictRemoval ? Math.max(0, removed - 1) : k;
      var show = visible && (!gone || strictRemoval);
      parts[i].visible = show;
      shownAt.push(show ? at : null);
      if (!show) continue;
      place(parts[i], readPose(cloud.poses[at], 7 * i));
      if (outcomes) parts[i].children.forEach(function (child) { child.material.color.setHex(COLORS[outcomes[i]]); });
    }
    return shownAt;
  }
  function countShown(shownAt) { return shownAt.filter(function (at) { return at !== null; }).length; }

  // Whose contacts are drawn: the #contacts choice, for the parts shown.
  var contactsChoice = document.getElementById('contacts');
  function addOption(value, label) {
    var option = document.createElement('option');
    option.value = value;
    option.textContent = label;
    contactsChoice.appendChild(option);
  }
  // Only the clouds whose contacts the page carries (aobest-view --contacts).
  var planningContacts = Boolean(data.planning.contacts);
  var freshContacts = Boolean(data.fresh && data.fresh.contacts);
  if (planningContacts) addOption('planning', 'planning');
  if (freshContacts) { addOption('fresh', 'fresh'); addOption('all', 'all'); }
  addOption('none', 'none');
  if (planningContacts) for (var pi = 0; pi < data.planning.count; ++pi) addOption('p' + pi, 'planning #' + pi);
  if (freshContacts) for (var fi = 0; fi < data.fresh.count; ++fi) addOption('f' + fi, 'fresh #' + fi);
  contactsChoice.disabled = !planningContacts && !freshContacts;
  function selected(kind, i) {
    var choice = contactsChoice.value;
    return choice === 'all' || choice === kind || choice === kind.charAt(0) + i;
  }
  function showContacts(planningAt, freshAt) {
    var used = 0;
    var force = 0;
    [[planningAt, data.planning, 'planning'], [freshAt, data.fresh, 'fresh']].forEach(function (c) {
      c[0].forEach(function (at, i) {
        if (at === null || !selected(c[2], i)) return;
        var before = used;
        used = drawContacts(c[1], at, i, used);
        for (var m = before; m < used; ++m) force += contactPool[m].forceN;
      });
    });
    for (var m = used; m < contactPool.length; ++m) contactPool[m].visible = false;
    return { drawn: used, forceN: force };
  }

  var status = document.getElementById('status');
  function update() {
    var k = Math.max(0, Math.min(samples - 1, Math.round(time * rate)));
    slider.value = String(k);
    document.getElementById('clock').textContent = 't = ' + time.toFixed(3) + ' s / ' + duration.toFixed(3) + ' s';
    place(setPointFrame, readPose(data.set_point[k], 0));
    var planningAt = showCloud(planning, data.planning, time, showPlanning.checked, null);
    var freshAt = data.fresh ? showCloud(fresh, data.fresh, time, showFresh.checked, data.fresh[semantics.value]) : [];
    var contacts = showContacts(planningAt, freshAt);
    drawPlot(time);
    render();
    if (status.dataset.status !== 'error') {
      status.dataset.particlesDrawn = String(countShown(planningAt));
      status.dataset.freshDrawn = String(countShown(freshAt));
      status.dataset.contactsDrawn = String(contacts.drawn);
      status.dataset.contactForce = contacts.forceN.toFixed(2);
      status.dataset.camera = vectorText(camera.position);
      status.dataset.target = vectorText(controls.target);
      status.dataset.time = time.toFixed(4);
      status.dataset.cloudBox = cloudBox(planning).join(',');
    }
  }

  // The planning cloud's box on the screen, in CSS pixels: x0,y0,x1,y1.
  function cloudBox(parts) {
    var box = new THREE.Box3();
    parts.forEach(function (p) { if (p.visible) box.expandByObject(p); });
    if (box.isEmpty()) return [];
    var rect = renderer.domElement.getBoundingClientRect();
    var x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (var c = 0; c < 8; ++c) {
      var v = new THREE.Vector3(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z);
      v.project(camera);
      var x = (v.x + 1) / 2 * rect.width, y = (1 - v.y) / 2 * rect.height;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
    return [x0, y0, x1, y1].map(function (x) { return Math.round(x); });
  }

  function render() { renderer.render(scene, camera); }

  function resize() {
    var w = container.clientWidth || window.innerWidth, h = container.clientHeight || window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    update();
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) time += (now - lastFrame) / 1000 * Number(speed.value);
    lastFrame = now;
    if (time >= duration) { time = duration; setPlaying(false); }
    update();
    if (playing) requestAnimationFrame(frame);
  }
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    lastFrame = null;
    if (on) {
      if (time >= duration) time = 0;
      requestAnimationFrame(frame);
    }
  }
  playButton.addEventListener('click', function () { setPlaying(!playing); });
  slider.addEventListener('input', function () { setPlaying(false); time = Number(slider.value) / rate; update(); });
  [semantics, showPlanning, showFresh, contactsChoice].forEach(function (e) { e.addEventListener('change', update); });
  controls.addEventListener('change', function () {
    status.dataset.camera = vectorText(camera.position);
    status.dataset.target = vectorText(controls.target);
  });
  window.addEventListener('resize', resize);

  // --- start: the URL (fragment over query), else play from the start -------------
  function vectorText(v) { return [v.x, v.y, v.z].map(function (x) { return Number(x.toPrecision(6)); }).join(','); }
  var fragment = {};
  [location.search.replace(/^\?/, ''), location.hash.replace(/^#/, '')].forEach(function (part) {
    part.split('&').forEach(function (kv) {
      var at = kv.indexOf('=');
      if (at > 0) fragment[decodeURIComponent(kv.slice(0, at))] = decodeURIComponent(kv.slice(at + 1));
    });
  });
  var urlErrors = [];
  function refuse(name, value, why) {
    urlErrors.push(name + ': value \'' + value + '\' ' + why);
  }
  // Three finite numbers x,y,z, or null (refused by name).
  function urlVector(name) {
    var value = fragment[name];
    if (value === undefined) return null;
    var parts = value.split(',');
    var numbers = parts.map(function (x) { return x.trim() === '' ? NaN : Number(x); });
    if (parts.length !== 3 || !numbers.every(isFinite)) {
      refuse(name, value, 'is not three numbers x,y,z in metres; the default camera is kept');
      return null;
    }
    return new THREE.Vector3(numbers[0], numbers[1], numbers[2]);
  }
  if (fragment.semantics === 'strict' || fragment.semantics === 'as_executed') semantics.value = fragment.semantics;
  else if (fragment.semantics !== undefined) refuse('semantics', fragment.semantics, 'is not strict or as_executed');
  if (fragment.fresh === '0') showFresh.checked = false;
  if (!data.fresh) { showFresh.checked = false; showFresh.disabled = true; semantics.disabled = true; }
  if (fragment.contacts !== undefined) {
    var known = Array.prototype.some.call(contactsChoice.options, function (o) { return o.value === fragment.contacts; });
    if (known) contactsChoice.value = fragment.contacts;
    else refuse('contacts', fragment.contacts, 'is not one of ' +
                Array.prototype.map.call(contactsChoice.options, function (o) { return o.value; })
                  .filter(function (v) { return !/^[pf][0-9]/.test(v); }).join(', ') +
                (planningContacts ? ', p0 to p' + (data.planning.count - 1) : '') +
                (freshContacts ? ', f0 to f' + (data.fresh.count - 1) : '') + ' on this page');
  }
  // Either one refused keeps both at the default: half a linked view is not the view.
  var errorsBefore = urlErrors.length;
  var urlCamera = urlVector('camera');
  var urlTarget = urlVector('target');
  if (urlErrors.length > errorsBefore) urlCamera = urlTarget = null;
  var cameraFrom = urlCamera || camera.position.clone();
  var targetFrom = urlTarget || controls.target.clone();
  if ((urlCamera || urlTarget) && cameraFrom.distanceTo(targetFrom) === 0) {
    var which = urlCamera ? 'camera' : 'target';
    refuse(which, fragment[which], 'puts the camera on its target; the default camera is kept');
  } else if (urlCamera || urlTarget) {
    camera.position.copy(cameraFrom);
    controls.target.copy(targetFrom);
    // A close-up must not be cut by the default near plane.
    camera.near = Math.min(camera.near, cameraFrom.distanceTo(targetFrom) / 20);
    controls.update();
  }
  var paused = fragment.t !== undefined;
  if (paused && !isFinite(Number(fragment.t))) { refuse('t', fragment.t, 'is not a time in seconds'); }
  time = paused ? Math.max(0, Math.min(duration, Number(fragment.t) || 0)) : 0;
  var message = document.getElementById('message');
  function say(text, isError) {
    message.textContent = text;
    message.dataset.kind = isError ? 'error' : 'info';
    message.style.display = text === '' ? 'none' : 'block';
  }
  say(urlErrors.join('; '), urlErrors.length > 0);
  status.dataset.urlErrors = String(urlErrors.length);

  // "link": the URL of what is on the screen now (time, camera, choices).
  document.getElementById('link').addEventListener('click', function () {
    setPlaying(false);
    var keys = ['t=' + time.toFixed(3), 'camera=' + vectorText(camera.position), 'target=' + vectorText(controls.target),
                'semantics=' + semantics.value, 'contacts=' + contactsChoice.value];
    if (!showFresh.checked && data.fresh) keys.push('fresh=0');
    var url = location.href.replace(/[?#].*$/, '') + '#' + keys.join('&');
    history.replaceState(null, '', url);
    var shown = 'this view: ' + url;
    say(shown, false);
    if (navigator.clipboard && navigator.clipboard.writeText)
      navigator.clipboard.writeText(url).then(function () { say(shown + ' (copied)', false); }, function () {});
  });
  resize();
  if (status.dataset.status !== 'error') {
    status.dataset.status = 'ok';
    status.dataset.particlesExpected = String(data.planning.count);
    status.dataset.loadMs = String(Math.round(performance.now()));  // navigation to the first drawn frame
    status.textContent = 'ok';
  }
  if (!paused) setPlaying(true);
})();
