// The replay page's behaviour (executive/replay/replay.js): draws the world of a pabt run with
// three.js, the tree at each tick (Graphviz SVG written with the page) and the timeline, and
// plays them back. The data come from the trace (docs/trace-format.md) through
// executive/replay/replay_page.cpp; see there for the layout of `DATA`.
(function () {
  'use strict';

  var scriptStartMs = Math.round(performance.now());  // three.js and the data parsed by now
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message || e)); });
  var consoleError = console.error.bind(console);
  console.error = function () {
    errors.push(Array.prototype.join.call(arguments, ' '));
    consoleError.apply(null, arguments);
  };

  var DATA = JSON.parse(document.getElementById('replay-data').textContent);
  var meta = DATA.meta, scene = DATA.scene, poses = DATA.poses, ticks = DATA.ticks;
  var trees = DATA.trees, timeline = DATA.timeline, routes = DATA.routes;
  var nodeTable = DATA.nodes;  // id -> [kind, name]
  // Samples list only the objects that changed since the one before (and those that left):
  // rebuild each sample's full set once, sharing the unchanged rows.
  (function fullObjectRows() {
    var rows = {};
    poses.forEach(function (p) {
      var next = Object.assign({}, rows);
      (p.gone || []).forEach(function (name) { delete next[name]; });
      p.objects.forEach(function (r) { next[r[0]] = r.slice(1); });
      p.rows = next;
      rows = next;
    });
  })();
  var tEnd = meta.t_end;
  var dt = 1 / meta.tick_hz;
  // The snapshots' colours (bt::status_fill_colour), written into the data by the page's writer.
  var STATUS_FILL = { S: DATA.fills.S, F: DATA.fills.F, R: DATA.fills.R };
  var IDLE_FILL = DATA.fills.idle;
  [['.lg-r', STATUS_FILL.R], ['.lg-s', STATUS_FILL.S], ['.lg-f', STATUS_FILL.F],
   ['.lg-i', IDLE_FILL], ['.lg-done', STATUS_FILL.S]].forEach(function (e) {
    document.querySelector(e[0]).style.background = e[1];
  });

  var cur = 0, playing = false, lastFrame = null;
  var slider = document.getElementById('slider');
  slider.max = String(Math.max(1, Math.round(tEnd / dt)));
  document.getElementById('title').textContent =
    meta.scenario + ' (seed ' + meta.seed + ', ' + meta.outcome.replace(/_/g, ' ') + ', ' + tEnd.toFixed(1) + ' s)';
  document.title = 'pabt replay: ' + meta.scenario;

  // ---- the world -------------------------------------------------------------------------

  var world = document.getElementById('world');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  world.appendChild(renderer.domElement);
  var view = new THREE.Scene();
  view.background = new THREE.Color(0xdde3e8);
  view.add(new THREE.HemisphereLight(0xffffff, 0x667788, 0.75));
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(3, -4, 8);
  view.add(sun);

  var fmin = scene.floor.min, fmax = scene.floor.max;
  var centre = new THREE.Vector3((fmin[0] + fmax[0]) / 2, (fmin[1] + fmax[1]) / 2, 0);
  var extent = Math.max(fmax[0] - fmin[0], fmax[1] - fmin[1]);
  // The camera frames what the run uses (furniture, regions, the base's route), not the whole
  // floor, which may be much larger.
  var used = new THREE.Box2();
  scene.furniture.forEach(function (f) {
    used.expandByPoint(new THREE.Vector2(f.position[0], f.position[1]));
  });
  scene.regions.forEach(function (r) {
    used.expandByPoint(new THREE.Vector2(r.min[0], r.min[1]));
    used.expandByPoint(new THREE.Vector2(r.max[0], r.max[1]));
  });
  poses.forEach(function (p) { used.expandByPoint(new THREE.Vector2(p.base[0], p.base[1])); });
  var usedSize = used.getSize(new THREE.Vector2());
  var span = Math.min(extent, Math.max(2, usedSize.x, usedSize.y) + 1);
  var look = new THREE.Vector3(used.min.x + usedSize.x / 2, used.min.y + usedSize.y / 2, 0);

  var perspective = new THREE.PerspectiveCamera(45, 1, 0.02, 200);
  perspective.up.set(0, 0, 1);
  perspective.position.set(look.x - 0.15 * span, look.y - 1.0 * span, 0.9 * span);
  var top = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 200);
  top.up.set(0, 1, 0);
  top.position.set(look.x, look.y, 50);
  top.lookAt(look);
  var camera = perspective;
  var controls = new THREE.OrbitControls(perspective, renderer.domElement);
  controls.target.copy(look);
  controls.update();
  var topControls = new THREE.OrbitControls(top, renderer.domElement);
  topControls.enableRotate = false;
  topControls.target.copy(look);
  topControls.enabled = false;
  controls.addEventListener('change', render);
  topControls.addEventListener('change', render);

  function colour(c) { return new THREE.Color(c[0], c[1], c[2]); }
  function material(c, opacity) {
    var m = new THREE.MeshLambertMaterial({ color: Array.isArray(c) ? colour(c) : c });
    if (opacity !== undefined && opacity < 1) { m.transparent = true; m.opacity = opacity; }
    return m;
  }
  // A mesh for a trace shape; cylinders lie along z, as in the world (three's lie along y).
  function shapeMesh(s, mat) {
    var g;
    if (s.type === 'box') {
      g = new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
    } else if (s.type === 'sphere') {
      g = new THREE.SphereBufferGeometry(s.radius, 20, 14);
    } else {
      g = new THREE.CylinderBufferGeometry(s.radius, s.radius, s.length, 24);
      g.rotateX(Math.PI / 2);
    }
    return new THREE.Mesh(g, mat);
  }
  function setPose(o, p) {  // p: [x, y, z, qx, qy, qz, qw]
    o.position.set(p[0], p[1], p[2]);
    o.quaternion.set(p[3], p[4], p[5], p[6]);
  }

  var floor = new THREE.Mesh(new THREE.PlaneBufferGeometry(fmax[0] - fmin[0], fmax[1] - fmin[1]),
                             material(0xf4f1ea));
  floor.position.copy(centre);
  view.add(floor);
  var grid = new THREE.GridHelper(Math.ceil(extent), Math.ceil(extent), 0xb0b0b0, 0xd0d0d0);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(centre.x, centre.y, 0.001);
  view.add(grid);
  // The floor's edge is a wall of the world.
  (function walls() {
    var h = 0.1, w = 0.03, m = material(0x555555);
    var sx = fmax[0] - fmin[0], sy = fmax[1] - fmin[1];
    [[centre.x, fmin[1], sx, w], [centre.x, fmax[1], sx, w],
     [fmin[0], centre.y, w, sy], [fmax[0], centre.y, w, sy]].forEach(function (b) {
      var mesh = shapeMesh({ type: 'box', size: [b[2], b[3], h] }, m);
      mesh.position.set(b[0], b[1], h / 2);
      view.add(mesh);
    });
  })();
  scene.furniture.forEach(function (f) {
    var mesh = shapeMesh({ type: 'box', size: f.size }, material(f.color, f.color[3]));
    mesh.position.set(f.position[0], f.position[1], f.position[2]);
    mesh.rotation.set(f.roll, f.pitch, f.yaw, 'ZYX');
    view.add(mesh);
  });
  scene.regions.forEach(function (r) {
    var size = [r.max[0] - r.min[0], r.max[1] - r.min[1], Math.max(0.002, r.max[2] - r.min[2])];
    var box = shapeMesh({ type: 'box', size: size }, material(0x3c8dde, 0.12));
    box.material.depthWrite = false;
    box.position.set((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2,
                     (r.min[2] + r.max[2]) / 2);
    var edges = new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry),
                                       new THREE.LineBasicMaterial({ color: 0x1f5fd6 }));
    box.add(edges);
    view.add(box);
  });
  if (scene.charger) {
    var ch = new THREE.Mesh(new THREE.CircleBufferGeometry(scene.charger.radius, 32),
                            material(0x2ecc71, 0.5));
    ch.position.set(scene.charger.position[0], scene.charger.position[1], 0.003);
    view.add(ch);
  }
  var objects = {};
  scene.objects.forEach(function (o) {
    var mesh = shapeMesh(o.shape, material(o.color));
    mesh.visible = false;
    objects[o.name] = mesh;
    view.add(mesh);
  });
  var movers = scene.movers.map(function (m) {
    var mesh = shapeMesh(m.shape, material(m.color));
    view.add(mesh);
    if (m.waypoints.length > 1) {
      var pts = m.waypoints.map(function (w) { return new THREE.Vector3(w[0], w[1], 0.004); });
      view.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
                              new THREE.LineDashedMaterial({ color: 0xaa3333 })));
    }
    return mesh;
  });
  // Names in the world: objects, regions and movers, as `pabt render` labels them, so that
  // the timeline's "item_1" and "bay_2" can be found. Sprites keep their size on the screen
  // in the 3D view (sizeAttenuation off) and are rescaled with the top-down view's zoom.
  var labels = [];
  function addLabel(text, colourCss) {
    var canvas = document.createElement('canvas'), ctx = canvas.getContext('2d');
    var px = 32, font = px + 'px Helvetica, Arial, sans-serif';
    ctx.font = font;
    canvas.width = Math.ceil(ctx.measureText(text).width) + 14;
    canvas.height = px + 12;
    ctx.font = font;
    ctx.fillStyle = 'rgba(255,255,255,0.78)';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = colourCss;
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 7, canvas.height / 2);
    var texture = new THREE.CanvasTexture(canvas);
    texture.minFilter = THREE.LinearFilter;
    var sprite = new THREE.Sprite(new THREE.SpriteMaterial({
      map: texture, depthTest: false, sizeAttenuation: false }));
    sprite.center.set(0.5, 0);
    sprite.renderOrder = 10;
    sprite.userData.aspect = canvas.width / canvas.height;
    labels.push(sprite);
    view.add(sprite);
    return sprite;
  }
  var LABEL_SCREEN_HEIGHT = 0.028;  // of the view's height
  function scaleLabels() {
    var h = camera === perspective ? LABEL_SCREEN_HEIGHT * 2 * Math.tan(perspective.fov * Math.PI / 360)
                                   : LABEL_SCREEN_HEIGHT * (top.top - top.bottom) / top.zoom;
    labels.forEach(function (l) { l.scale.set(h * l.userData.aspect, h, 1); });
  }
  scene.regions.forEach(function (r) {
    addLabel(r.name, '#1f5fd6').position.set((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2,
                                             r.max[2] + 0.02);
  });
  var objectLabels = {};
  scene.objects.forEach(function (o) { objectLabels[o.name] = addLabel(o.name, '#222'); });
  var moverLabels = scene.movers.map(function (m) { return addLabel(m.name, '#a11'); });

  // The visual meshes, each once (page_meshes.hpp): positions quantised to 16 bits over the
  // mesh's box, indices 16 or 32 bits, both base64.
  function bytesOf(b64) {
    var text = atob(b64), bytes = new Uint8Array(text.length);
    for (var i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return bytes.buffer;
  }
  var meshGeometries = (DATA.meshes || []).map(function (m) {
    var q = new Uint16Array(bytesOf(m.positions)), p = new Float32Array(q.length);
    for (var i = 0; i < q.length; ++i) p[i] = m.min[i % 3] + m.step[i % 3] * q[i];
    var idx = m.index_bytes === 4 ? new Uint32Array(bytesOf(m.indices))
                                  : new Uint16Array(bytesOf(m.indices));
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setIndex(new THREE.BufferAttribute(idx, 1));
    g.computeVertexNormals();
    return g;
  });
  var robotMaterial = material(0x8e9aaf), tcpMaterial = material(0x34495e);
  var meshMaterials = {};  // by colour: a published robot has a handful
  function visualMaterial(v, fallback) {
    var c = v.color, key = c ? c.join(',') : (fallback === tcpMaterial ? 'tcp' : 'robot');
    if (!meshMaterials[key]) {
      var m = new THREE.MeshPhongMaterial({ color: c ? colour(c) : fallback.color,
                                            flatShading: true, shininess: 20 });
      if (c && c[3] < 1) { m.transparent = true; m.opacity = c[3]; }
      meshMaterials[key] = m;
    }
    return meshMaterials[key];
  }
  // A link is drawn from its URDF <visual> geometry when the page has it, else from its
  // collision shapes.
  var links = scene.robot.links.map(function (l) {
    var g = new THREE.Group(), fallback = l.arm ? tcpMaterial : robotMaterial;
    (l.visuals || l.collisions).forEach(function (c) {
      var mesh;
      if (c.shape.type === 'mesh') {
        mesh = new THREE.Mesh(meshGeometries[c.shape.mesh], visualMaterial(c, fallback));
      } else {
        mesh = shapeMesh(c.shape, c.color ? material(c.color, c.color[3]) : fallback);
      }
      setPose(mesh, c.origin);
      g.add(mesh);
    });
    view.add(g);
    return g;
  });
  // The route the base took (grey) and the route the current drive follows (blue).
  var trail = new THREE.Line(new THREE.BufferGeometry().setFromPoints(poses.map(function (p) {
    return new THREE.Vector3(p.base[0], p.base[1], 0.006);
  })), new THREE.LineBasicMaterial({ color: 0x888888 }));
  view.add(trail);
  var routeLine = new THREE.Line(new THREE.BufferGeometry(),
                                 new THREE.LineBasicMaterial({ color: 0x1f5fd6 }));
  view.add(routeLine);
  var shownRoute = -1;

  function resize() {
    var w = world.clientWidth, h = world.clientHeight;
    renderer.setSize(w, h);
    perspective.aspect = w / h;
    perspective.updateProjectionMatrix();
    var half = span * 0.55, a = w / h;
    top.left = -half * a; top.right = half * a; top.top = half; top.bottom = -half;
    top.updateProjectionMatrix();
    render();
  }
  function render() {
    scaleLabels();
    renderer.render(view, camera);
  }
  window.addEventListener('resize', resize);

  document.getElementById('view').addEventListener('click', function (e) {
    var toTop = camera === perspective;
    camera = toTop ? top : perspective;
    controls.enabled = !toTop;
    topControls.enabled = toTop;
    e.target.textContent = toTop ? '3D' : 'top-down';
    render();
  });

  // The sample at or before `t` (binary search over a sorted array of {t} or [t, ...]).
  function indexAt(list, t, key) {
    var lo = 0, hi = list.length - 1, found = -1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (key(list[mid]) <= t + 1e-9) { found = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return found;
  }
  function sampleT(p) { return p.t; }

  var qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  function lerpPose(o, a, b, f) {
    o.position.set(a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f);
    qa.set(a[3], a[4], a[5], a[6]);
    qb.set(b[3], b[4], b[5], b[6]);
    o.quaternion.copy(qa).slerp(qb, f);
  }

  function showWorld(t) {
    var i = Math.max(0, indexAt(poses, t, sampleT));
    var a = poses[i], b = poses[Math.min(i + 1, poses.length - 1)];
    var f = b.t > a.t ? Math.min(1, Math.max(0, (t - a.t) / (b.t - a.t))) : 0;
    links.forEach(function (g, k) { lerpPose(g, a.links[k], b.links[k], f); });
    var ra = a.rows, rb = b.rows, held = {};
    Object.keys(a.held).forEach(function (arm) { held[a.held[arm]] = arm; });
    Object.keys(objects).forEach(function (name) {
      var mesh = objects[name];
      mesh.visible = name in ra;
      if (!mesh.visible) return;
      lerpPose(mesh, ra[name], rb[name] || ra[name], f);
      mesh.material.emissive.setHex(name in held ? 0x444400 : 0x000000);
    });
    Object.keys(objectLabels).forEach(function (name) {
      var l = objectLabels[name], mesh = objects[name];
      l.visible = mesh.visible;
      l.position.set(mesh.position.x, mesh.position.y, mesh.position.z + 0.06);
    });
    movers.forEach(function (m, k) {
      var pa = a.movers[k], pb = b.movers[k] || pa;
      m.position.set(pa[0] + (pb[0] - pa[0]) * f, pa[1] + (pb[1] - pa[1]) * f,
                     pa[2] + (pb[2] - pa[2]) * f);
      moverLabels[k].position.set(m.position.x, m.position.y, m.position.z + 0.3);
    });
    var r = indexAt(routes, t, sampleT);
    if (r !== shownRoute) {
      shownRoute = r;
      routeLine.geometry.dispose();
      routeLine.geometry = new THREE.BufferGeometry().setFromPoints(r < 0 ? [] :
        routes[r].path.map(function (p) { return new THREE.Vector3(p[0], p[1], 0.012); }));
    }
    var heldText = Object.keys(a.held).map(function (arm) { return arm + ' holds ' + a.held[arm]; });
    document.getElementById('status').textContent =
      'base (' + a.base[0].toFixed(2) + ', ' + a.base[1].toFixed(2) + ', ' +
      a.base[2].toFixed(2) + ' rad)   battery ' + a.battery.toFixed(1) + '\n' +
      (heldText.length ? heldText.join(', ') : 'grippers empty') +
      (r >= 0 ? '\nroute to ' + routes[r].place : '');
    render();
  }

  // ---- the tree --------------------------------------------------------------------------

  var treeBox = document.getElementById('tree');
  var shownTree = -1, shownSvg = -1, nodeShapes = {}, parsedStatuses = {};
  function kindOf(id) { return nodeTable[id] ? nodeTable[id][0] : ''; }
  function statusesOf(k) {  // tick k's "12S 13F" as {12: 'S', 13: 'F'}
    if (parsedStatuses[k]) return parsedStatuses[k];
    var out = {};
    ticks[k][2].split(' ').forEach(function (e) {
      if (e) out[e.slice(0, -1)] = e.slice(-1);
    });
    parsedStatuses[k] = out;
    return out;
  }
  var drawnVersions = trees.filter(function (t) { return t.svg !== undefined; }).length;
  function showTreeVersion(v) {
    if (v === shownTree) return;
    shownTree = v;
    if (v < 0) { treeBox.innerHTML = ''; nodeShapes = {}; shownSvg = -1; return; }
    var w = trees[v].show;
    document.getElementById('tree-title').textContent =
      'Tree at ' + trees[v].t.toFixed(2) + ' s (' + trees[v].count + ' nodes' +
      (trees[v].label ? ', after ' + trees[v].label : '') + ')' +
      (w !== v ? ' drawn as of ' + trees[w].t.toFixed(2) + ' s (' + drawnVersions + ' of ' +
                 trees.length + ' versions drawn, to keep the page small)' : '');
    if (w === shownSvg) return;
    shownSvg = w;
    nodeShapes = {};
    treeBox.innerHTML = trees[w].svg;
    treeBox.querySelectorAll('g.node').forEach(function (g) {
      var name = g.querySelector('title').textContent;
      if (!/^n\d+$/.test(name)) return;  // a box of folded children ("... N more"): no status
      var id = name.slice(1);
      var shapes = Array.prototype.filter.call(g.querySelectorAll('polygon, ellipse, path'),
        function (s) { return s.getAttribute('fill') !== 'none'; });
      nodeShapes[id] = { g: g, shapes: shapes };
      g.addEventListener('click', function () { showHistory(id); });
    });
  }
  function showTick(k) {
    showTreeVersion(k < 0 ? (trees.length ? 0 : -1) : ticks[k][1]);
    var st = k < 0 ? {} : statusesOf(k);
    Object.keys(nodeShapes).forEach(function (id) {
      var s = st[id], running = s === 'R' && kindOf(id) === 'Action';
      nodeShapes[id].shapes.forEach(function (shape) {
        shape.setAttribute('fill', s ? STATUS_FILL[s] : IDLE_FILL);
      });
      nodeShapes[id].g.classList.toggle('running-action', running);
      var outline = nodeShapes[id].shapes[0];
      if (outline) {
        if (running) {
          outline.setAttribute('data-stroke', outline.getAttribute('data-stroke') ||
                               outline.getAttribute('stroke'));
          outline.setAttribute('stroke', '#d01010');
          outline.setAttribute('stroke-width', '4');
        } else if (outline.getAttribute('data-stroke')) {
          outline.setAttribute('stroke', outline.getAttribute('data-stroke'));
          outline.removeAttribute('stroke-width');
          outline.removeAttribute('data-stroke');
        }
      }
    });
    if (k >= 0) {
      var running = treeBox.querySelector('g.running-action');
      if (running) running.scrollIntoView({ block: 'nearest', inline: 'nearest' });
    }
  }

  function showHistory(id) {
    var box = document.getElementById('node-history');
    var name = (nodeTable[id] ? nodeTable[id][1] + ' ' : '') + '#' + id;
    var spans = [], last = null;
    for (var k = 0; k < ticks.length && spans.length < 300; ++k) {
      var s = statusesOf(k)[id] || null;
      if (s !== last) {
        if (s) spans.push([ticks[k][0], s]);
        last = s;
      }
    }
    var events = timeline.filter(function (e) { return String(e.node) === id; });
    box.innerHTML = '';
    var h = document.createElement('b');
    h.textContent = name + ': ';
    box.appendChild(h);
    box.appendChild(document.createTextNode(spans.map(function (x) {
      return x[0].toFixed(2) + ' s ' + ({ S: 'SUCCESS', F: 'FAILURE', R: 'RUNNING' })[x[1]];
    }).join(', ') || 'never ticked'));
    events.forEach(function (e) {
      var d = document.createElement('div');
      d.textContent = e.t.toFixed(2) + ' s ' + e.text;
      box.appendChild(d);
    });
  }

  // ---- the timeline ----------------------------------------------------------------------

  var list = document.getElementById('timeline'), items = [];
  timeline.forEach(function (e) {
    var li = document.createElement('li');
    li.className = e.kind + (e.minor ? ' minor' : '');
    var t = document.createElement('span');
    t.className = 't';
    t.textContent = e.t.toFixed(2);
    li.appendChild(t);
    li.appendChild(document.createTextNode(e.text));
    li.title = e.text;
    if (e.minor) li.hidden = true;
    li.addEventListener('click', function () { pause(); setTime(e.t); });
    list.appendChild(li);
    items.push(li);
  });
  document.getElementById('show-ticks').addEventListener('change', function (ev) {
    items.forEach(function (li, k) { if (timeline[k].minor) li.hidden = !ev.target.checked; });
  });
  var currentItem = null;
  function showTimeline(t) {
    var k = indexAt(timeline, t, sampleT);
    var li = k < 0 ? null : items[k];
    if (li === currentItem) return;
    if (currentItem) currentItem.classList.remove('current');
    currentItem = li;
    if (li) {
      li.classList.add('current');
      li.scrollIntoView({ block: 'nearest' });
    }
  }

  // ---- time ------------------------------------------------------------------------------

  function tickAt(t) { return indexAt(ticks, t, function (x) { return x[0]; }); }
  function setTime(t) {
    cur = Math.min(tEnd, Math.max(0, t));
    slider.value = String(Math.round(cur / dt));
    document.getElementById('clock').textContent = cur.toFixed(2) + ' / ' + tEnd.toFixed(2) + ' s';
    showWorld(cur);
    showTick(tickAt(cur));
    showTimeline(cur);
  }
  slider.addEventListener('input', function () { setTime(Number(slider.value) * dt); });

  var playButton = document.getElementById('play');
  var speed = document.getElementById('speed');
  function pause() { playing = false; playButton.innerHTML = '&#9654;'; }
  function advance(seconds) {
    setTime(cur + seconds);
    if (cur >= tEnd) pause();
  }
  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) advance(Math.min(0.25, (now - lastFrame) / 1000) * Number(speed.value));
    lastFrame = now;
    if (playing) requestAnimationFrame(frame);
  }
  function play() {
    if (cur >= tEnd) setTime(0);
    playing = true;
    lastFrame = null;
    playButton.innerHTML = '&#10074;&#10074;';
    requestAnimationFrame(frame);
  }
  playButton.addEventListener('click', function () { if (playing) pause(); else play(); });
  document.addEventListener('keydown', function (e) {
    if (e.code === 'Space' && e.target === document.body) {
      e.preventDefault();
      if (playing) pause(); else play();
    }
  });

  var builtMs = Math.round(performance.now());
  resize();
  var renderedMs = Math.round(performance.now());
  setTime(0);
  var loadedMs = Math.round(performance.now());  // since navigation started: the load time
  document.body.setAttribute('data-loaded-ms', String(loadedMs));

  // ---- self-test (page.html#selftest): what the browser test checks --------------------

  function robotSignature() {
    return links.map(function (g) {
      return g.position.toArray().map(function (v) { return v.toFixed(3); }).join(',');
    }).join(';');
  }
  function fillsOf(ids) {
    return ids.map(function (id) {
      return nodeShapes[id] && nodeShapes[id].shapes[0] ?
        nodeShapes[id].shapes[0].getAttribute('fill') : '';
    }).join(',');
  }
  function selftest() {
    var r = { errors: [], webgl: !!renderer.getContext(), load_ms: loadedMs,
              script_start_ms: scriptStartMs, built_ms: builtMs, first_render_ms: renderedMs };
    try {
      setTime(0);
      var robot0 = robotSignature();
      // Play to the end the way the play button does, frame by frame of 1/30 s at 10x.
      playing = true;
      var frames = 0;
      while (playing && frames < 1e6) { advance(10 / 30); ++frames; }
      r.played_to_end = cur >= tEnd - 1e-9;
      r.frames = frames;
      // Moving the slider moves the robot.
      slider.value = String(Math.round(Number(slider.max) / 2));
      slider.dispatchEvent(new Event('input'));
      r.robot_moved = robotSignature() !== robot0;
      // ... and recolours the tree: two ticks of one tree version with different statuses.
      var k0 = tickAt(cur), k1 = -1;
      for (var k = k0 + 1; k < ticks.length; ++k) {
        if (ticks[k][1] !== ticks[k0][1]) break;
        if (ticks[k][2] !== ticks[k0][2]) { k1 = k; break; }
      }
      if (k1 < 0) {
        for (k = k0 - 1; k >= 0 && ticks[k][1] === ticks[k0][1]; --k) {
          if (ticks[k][2] !== ticks[k0][2]) { k1 = k; break; }
        }
      }
      var ids = Object.keys(nodeShapes);
      var before = fillsOf(ids);
      if (k1 >= 0) {
        slider.value = String(Math.round(ticks[k1][0] / dt));
        slider.dispatchEvent(new Event('input'));
      }
      r.colours_changed = k1 >= 0 && fillsOf(ids) !== before;
      r.tree_nodes = ids.length;
      var pixel = new Uint8Array(4);
      var gl = renderer.getContext();
      render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      r.drawn = true;
    } catch (e) {
      r.errors.push(String(e && e.stack || e));
    }
    r.errors = r.errors.concat(errors);
    r.pass = r.webgl && r.played_to_end && r.robot_moved && r.colours_changed &&
             r.errors.length === 0;
    var out = document.getElementById('selftest-result');
    out.textContent = 'SELFTEST ' + (r.pass ? 'PASS ' : 'FAIL ') + JSON.stringify(r);
  }
  if (location.hash === '#selftest') selftest();
})();
