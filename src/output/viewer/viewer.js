// quadgrasp's grasp viewer (inlined into the page by quadgrasp's output stage). Reads the data
// object in #qg-data (see src/output/viewer_data.hpp), draws with three.js, renders on demand.
(function () {
  'use strict';
  var scriptStart = performance.now();
  var data = JSON.parse(document.getElementById('qg-data').textContent);
  var view = document.getElementById('qg-view');

  // Colours (0xRRGGBB) of the selected grasp's parts, of the other grasps, of contacts.
  var PAD_COLOR = 0x1ccc33, FINGER_COLOR = 0x8ce699, PALM_COLOR = 0x9bd9a5;
  var FRAME_MARGIN = 1.1;  // the framing sphere's radius, times this, fills the picture
  var OTHER_COLOR = 0x999999, OTHER_OPACITY = 0.1, PALM_OPACITY = 0.55;
  var CONTACT_COLOR = 0xff00cc, SUPPORT_COLOR = 0xc8b48c, RAW_COLOR = 0xb4b4b4;
  // The legend's swatch per class: the hue surface_colors gives the type at full value.
  var CATEGORY = [
    ['plane', 'planes', [64, 130, 230]], ['ellipsoid', 'ellipsoids', [230, 60, 60]],
    ['cylinder', 'cylinders', [60, 200, 60]], ['hyperboloid', 'hyperboloids', [225, 210, 50]],
    ['unassigned', 'unassigned / other', data.unassigned_color]];

  function decode(base64, Type) {
    var bytes = atob(base64), buffer = new ArrayBuffer(bytes.length), u8 = new Uint8Array(buffer);
    for (var i = 0; i < bytes.length; ++i) u8[i] = bytes.charCodeAt(i);
    return new Type(buffer);
  }

  var positions = decode(data.mesh.positions, Float32Array);
  var indices = decode(data.mesh.indices, Uint32Array);
  var faceSurface = decode(data.mesh.face_surface, Int32Array);
  var outline = decode(data.mesh.outline, Float32Array);

  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  } catch (e) {
    window.qgRecordError('WebGL is not available: ' + e.message);
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f2, 1);
  view.appendChild(renderer.domElement);
  var scene = new THREE.Scene();

  // The object: flat-shaded, a colour per face from its surface (faces expanded so each has
  // its own vertices); the raw mesh shares the indexed geometry with a wireframe on top.
  var faceCount = indices.length / 3;
  var flat = new Float32Array(9 * faceCount), colors = new Float32Array(9 * faceCount);
  for (var f = 0; f < faceCount; ++f) {
    var s = faceSurface[f];
    var c = s >= 0 && s < data.surfaces.length ? data.surfaces[s].color : data.unassigned_color;
    for (var k = 0; k < 3; ++k) {
      var v = indices[3 * f + k];
      for (var a = 0; a < 3; ++a) {
        flat[9 * f + 3 * k + a] = positions[3 * v + a];
        colors[9 * f + 3 * k + a] = c[a] / 255;
      }
    }
  }
  var surfaceGeometry = new THREE.BufferGeometry();
  surfaceGeometry.setAttribute('position', new THREE.BufferAttribute(flat, 3));
  surfaceGeometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  surfaceGeometry.computeVertexNormals();
  var surfaceMesh = new THREE.Mesh(surfaceGeometry, new THREE.MeshLambertMaterial(
      {vertexColors: THREE.VertexColors, side: THREE.DoubleSide}));
  var outlineGeometry = new THREE.BufferGeometry();
  outlineGeometry.setAttribute('position', new THREE.BufferAttribute(outline, 3));
  var outlines = new THREE.LineSegments(outlineGeometry, new THREE.LineBasicMaterial({color: 0x202020}));
  var rawGeometry = new THREE.BufferGeometry();
  rawGeometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  rawGeometry.setIndex(new THREE.BufferAttribute(indices, 1));
  rawGeometry.computeVertexNormals();
  var raw = new THREE.Group();
  raw.add(new THREE.Mesh(rawGeometry, new THREE.MeshLambertMaterial(
      {color: RAW_COLOR, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1,
       polygonOffsetUnits: 1})));
  raw.visible = false;
  // The wireframe (every edge) is built when first shown: it is the slowest part of the setup.
  function showRaw(on) {
    if (on && raw.children.length === 1)
      raw.add(new THREE.LineSegments(new THREE.WireframeGeometry(rawGeometry),
                                     new THREE.LineBasicMaterial({color: 0x505050})));
    raw.visible = on;
    surfacesGroup.visible = !on;
  }
  var surfacesGroup = new THREE.Group();
  surfacesGroup.add(surfaceMesh);
  surfacesGroup.add(outlines);
  scene.add(surfacesGroup);
  scene.add(raw);

  surfaceGeometry.computeBoundingBox();
  var box = surfaceGeometry.boundingBox, center = new THREE.Vector3(), size = new THREE.Vector3();
  box.getCenter(center);
  box.getSize(size);
  var extent = Math.max(size.length(), 1e-6);  // m, the bounding box's diagonal

  scene.add(new THREE.AxesHelper(0.6 * extent));
  scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 0.75));
  var camera = new THREE.PerspectiveCamera(35, 1, extent / 200, extent * 50);
  var headLight = new THREE.DirectionalLight(0xffffff, 0.55);
  headLight.position.set(0.3, 0.6, 1);
  camera.add(headLight);
  scene.add(camera);

  // The support plane: a square around the object's footprint on it.
  if (data.support) {
    var n, offset;
    if (Array.isArray(data.support)) {
      n = new THREE.Vector3(data.support[0], data.support[1], data.support[2]);
      offset = -data.support[3];
    } else {
      n = new THREE.Vector3().fromArray(data.support.normal);
      offset = data.support.offset !== undefined ? data.support.offset : -(data.support.d || 0);
    }
    var length = n.length();
    if (length > 0) {
      n.divideScalar(length);
      offset /= length;
      var plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(2 * extent, 2 * extent),
          new THREE.MeshLambertMaterial({color: SUPPORT_COLOR, transparent: true, opacity: 0.45,
                                         side: THREE.DoubleSide, depthWrite: false}));
      plane.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
      plane.position.copy(center).addScaledVector(n, offset - n.dot(center));
      scene.add(plane);
    }
  }

  // The grasps: the gripper's boxes (posed in the object frame by quadgrasp) per grasp.
  var boxGeometry = new THREE.BoxBufferGeometry(2, 2, 2);
  var graspGroups = data.grasps.map(function (g) {
    var group = new THREE.Group();
    g.boxes.forEach(function (b) {
      var mesh = new THREE.Mesh(boxGeometry, new THREE.MeshLambertMaterial({color: OTHER_COLOR}));
      mesh.matrixAutoUpdate = false;
      mesh.matrix.fromArray(b.matrix).multiply(new THREE.Matrix4().makeScale(b.half[0], b.half[1], b.half[2]));
      mesh.userData.part = b.part;
      group.add(mesh);
    });
    scene.add(group);
    return group;
  });
  var contactMarks = new THREE.Group();
  scene.add(contactMarks);

  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.screenSpacePanning = true;
  controls.addEventListener('change', render);

  function partStyle(material, part, selected) {
    material.transparent = !selected || part === 'palm';
    material.opacity = selected ? (part === 'palm' ? PALM_OPACITY : 1) : OTHER_OPACITY;
    material.depthWrite = selected && part !== 'palm';
    material.color.setHex(!selected ? OTHER_COLOR
        : part.indexOf('pad') === 0 ? PAD_COLOR : part === 'palm' ? PALM_COLOR : FINGER_COLOR);
  }

  var selected = -1;
  function select(index, reframe) {
    if (index < 0 || index >= data.grasps.length) return;
    selected = index;
    var showOthers = document.getElementById('qg-others').checked;
    graspGroups.forEach(function (group, i) {
      group.visible = i === index || showOthers;
      group.children.forEach(function (m) {
        partStyle(m.material, m.userData.part, i === index);
        m.renderOrder = i === index ? 0 : 1;
      });
    });
    var g = data.grasps[index];
    while (contactMarks.children.length) contactMarks.remove(contactMarks.children[0]);
    var markRadius = 0.012 * extent, arrowLength = 0.18 * extent;
    g.contacts.forEach(function (k) {
      var p = new THREE.Vector3().fromArray(k.position), dir = new THREE.Vector3().fromArray(k.normal);
      var dot = new THREE.Mesh(new THREE.SphereBufferGeometry(markRadius, 16, 12),
                               new THREE.MeshBasicMaterial({color: CONTACT_COLOR, depthTest: false}));
      dot.position.copy(p);
      dot.renderOrder = 2;
      contactMarks.add(dot);
      if (dir.lengthSq() > 0) {
        var arrow = new THREE.ArrowHelper(dir.normalize(), p, arrowLength, CONTACT_COLOR);
        arrow.renderOrder = 2;
        arrow.line.material.depthTest = false;
        arrow.cone.material.depthTest = false;
        contactMarks.add(arrow);
      }
    });
    if (reframe && document.getElementById('qg-follow').checked) frameGrasp(g);
    showNumbers(g);
    var rows = document.querySelectorAll('#qg-grasps tr.row');
    for (var r = 0; r < rows.length; ++r) rows[r].className = r === index ? 'row selected' : 'row';
    render();
  }

  // The radius (m) of a sphere about `target` holding the object and the grasp's fingers and
  // pads (the palm, often far wider than the object, may run out of the picture).
  function framingRadius(target, g) {
    var r = target.distanceTo(center) + 0.5 * extent, corner = new THREE.Vector3();
    (g ? g.boxes : []).forEach(function (b) {
      if (b.part === 'palm') return;
      var m = new THREE.Matrix4().fromArray(b.matrix);
      for (var i = 0; i < 8; ++i) {
        corner.set(i & 1 ? b.half[0] : -b.half[0], i & 2 ? b.half[1] : -b.half[1],
                   i & 4 ? b.half[2] : -b.half[2]).applyMatrix4(m);
        r = Math.max(r, corner.distanceTo(target));
      }
    });
    return r;
  }

  // Puts the camera on direction `dir` from `target`, far enough to see the framing sphere.
  function place(target, dir, radius) {
    controls.target.copy(target);
    var halfFov = THREE.MathUtils ? THREE.MathUtils.degToRad(camera.fov / 2) : camera.fov * Math.PI / 360;
    var fit = Math.min(halfFov, Math.atan(Math.tan(halfFov) * camera.aspect));
    camera.position.copy(target).addScaledVector(dir, FRAME_MARGIN * radius / Math.sin(fit));
    camera.near = radius / 100;
    camera.far = radius * 100;
    camera.updateProjectionMatrix();
    controls.update();
  }

  // Looks along the TCP frame's y axis (tilted a little), so the closing axis x runs across
  // the picture and the palm sits beside the fingers rather than in front of them; aimed
  // between the TCP and the object's centre, the object in the middle of the picture.
  function frameGrasp(g) {
    var m = new THREE.Matrix4().fromArray(g.tcp);
    var x = new THREE.Vector3(), y = new THREE.Vector3(), z = new THREE.Vector3();
    m.extractBasis(x, y, z);
    var tcp = new THREE.Vector3().setFromMatrixPosition(m);
    var dir = y.clone().multiplyScalar(-1).addScaledVector(z, -0.35).addScaledVector(x, 0.25).normalize();
    camera.up.copy(Math.abs(dir.z) > 0.9 ? z.clone().multiplyScalar(-1) : new THREE.Vector3(0, 0, 1));
    var target = tcp.clone().lerp(center, 0.5);
    place(target, dir, framingRadius(target, g));
  }

  function format(value) {
    if (typeof value === 'number') return Number.isInteger(value) ? String(value) : value.toPrecision(4);
    if (value === null || value === undefined) return '-';
    if (Array.isArray(value)) return value.map(format).join(', ');
    return String(value);
  }
  function mm(value) { return typeof value === 'number' ? (1000 * value).toFixed(1) + ' mm' : '-'; }
  function holdText(g) {
    if (g.hold_class) return g.hold_class;
    if (g.holds_weight === undefined) return '-';
    return g.holds_weight ? 'holds' : 'no hold';
  }

  function cell(row, text, tag) {
    var c = document.createElement(tag || 'td');
    c.textContent = text;
    row.appendChild(c);
  }

  function showNumbers(g) {
    document.getElementById('qg-numbers-title').textContent = 'Grasp ' + g.rank;
    var table = document.getElementById('qg-numbers');
    table.textContent = '';
    var rows = [['kind', g.kind], ['surfaces', format(g.surfaces)], ['width', mm(g.width)],
                ['closing width', mm(g.closing_width)], ['score', format(g.score)],
                ['epsilon', format(g.epsilon)], ['hold', holdText(g)],
                ['max mass', typeof g.max_mass === 'number' ? (1000 * g.max_mass).toFixed(0) + ' g' : '-'],
                ['CoM offset', mm(g.com_offset) + ' (max ' + mm(g.max_com_offset) + ')']];
    if (g.support_clearance !== undefined) rows.push(['support clearance', mm(g.support_clearance)]);
    if (g.alternatives !== undefined) rows.push(['alternatives', format(g.alternatives)]);
    if (g.verdict) rows.push(['validation', g.verdict]);
    g.contacts.forEach(function (k, i) {
      rows.push(['contact ' + (i + 1), 'surface ' + format(k.surface) + ', pressure model ' + format(k.pressure)]);
      rows.push(['  position', k.position.map(function (p) { return (1000 * p).toFixed(1); }).join(', ') + ' mm']);
      rows.push(['  normal', k.normal.map(function (p) { return p.toFixed(3); }).join(', ')]);
      if (k.normal_force !== undefined) rows.push(['  force', format(k.normal_force) + ' N']);
    });
    rows.forEach(function (r) {
      var tr = document.createElement('tr');
      cell(tr, r[0]);
      cell(tr, r[1]);
      table.appendChild(tr);
    });
  }

  function buildPanel() {
    var legend = document.getElementById('qg-legend'), counts = {};
    for (var f = 0; f < faceCount; ++f) {
      var s = faceSurface[f];
      var cat = s >= 0 && s < data.surfaces.length ? data.surfaces[s].category : 'unassigned';
      counts[cat] = (counts[cat] || 0) + 1;
    }
    CATEGORY.forEach(function (c) {
      var div = document.createElement('div'), sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = 'rgb(' + c[2].join(',') + ')';
      div.appendChild(sw);
      var surfaces = data.surfaces.filter(function (s) { return s.category === c[0]; }).length;
      div.appendChild(document.createTextNode(c[1] + ': ' + surfaces + ' surfaces, ' + (counts[c[0]] || 0) + ' faces'));
      legend.appendChild(div);
    });
    var table = document.getElementById('qg-grasps');
    var head = document.createElement('tr');
    ['rank', 'kind', 'width', 'score', 'hold', 'validation'].forEach(function (t) { cell(head, t, 'th'); });
    table.appendChild(head);
    data.grasps.forEach(function (g, i) {
      var tr = document.createElement('tr');
      tr.className = 'row';
      cell(tr, g.rank);
      cell(tr, g.kind);
      cell(tr, mm(g.width));
      cell(tr, format(g.score));
      cell(tr, holdText(g));
      cell(tr, g.verdict || '-');
      tr.addEventListener('click', function () {
        history.replaceState(null, '', '#grasp=' + g.rank);
        select(i, true);
      });
      table.appendChild(tr);
    });
    if (!data.grasps.length) {
      var tr = document.createElement('tr');
      cell(tr, data.gripper ? 'no feasible grasp in the plan' : 'no plan given (--grasps PLAN.json)');
      table.appendChild(tr);
    }
    var modes = document.querySelectorAll('input[name=qg-mode]');
    for (var m = 0; m < modes.length; ++m) {
      modes[m].addEventListener('change', function (e) {
        showRaw(e.target.value === 'raw');
        render();
      });
    }
    document.getElementById('qg-others').addEventListener('change', function () { select(selected, false); });
  }

  // #grasp=N: the grasp of rank N (else the N-th listed).
  function fromHash() {
    var match = /grasp=(\d+)/.exec(location.hash);
    if (!match) return 0;
    var n = parseInt(match[1], 10);
    for (var i = 0; i < data.grasps.length; ++i) if (data.grasps[i].rank === n) return i;
    return Math.min(Math.max(n - 1, 0), data.grasps.length - 1);
  }

  function resize() {
    var w = Math.max(view.clientWidth, 1), h = Math.max(view.clientHeight, 1);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }

  var firstFrame = true;
  function render() {
    if (firstFrame) document.body.setAttribute('data-scene-ready-ms', performance.now().toFixed(1));
    renderer.render(scene, camera);
    if (firstFrame) {
      firstFrame = false;
      document.body.setAttribute('data-first-frame-ms', performance.now().toFixed(1));
      document.body.setAttribute('data-viewer-script-ms', scriptStart.toFixed(1));
    }
  }

  buildPanel();
  window.addEventListener('resize', resize);
  window.addEventListener('hashchange', function () { select(fromHash(), true); });
  var w = Math.max(view.clientWidth, 1), h = Math.max(view.clientHeight, 1);
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.up.set(0, 0, 1);
  place(center, new THREE.Vector3(1.0, -1.6, 0.9).normalize(), framingRadius(center, null));
  if (data.grasps.length) select(fromHash(), true);
  else render();
  (window.qgPendingErrors || []).forEach(window.qgRecordError);
  document.body.setAttribute('data-grasp-count', String(data.grasps.length));
  document.body.setAttribute('data-selected', selected >= 0 ? String(data.grasps[selected].rank) : '');
  window.addEventListener('hashchange', function () {
    document.body.setAttribute('data-selected', String(data.grasps[selected].rank));
  });
})();
