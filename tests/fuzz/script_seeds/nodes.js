function initialize() { count_changed = ints.length; strings_changed = s; }
function set_time(v, ts) {
  var n = Browser.createVrmlFromString('Transform { children Shape { geometry Sphere { radius 0.5 } } }');
  nodes_changed = n;
  t.set_scale = new SFVec3f(2, 2, 2);
  Browser.addRoute(n[0], 'translation_changed', t, 'set_center');
  on_changed = !on_changed;
}
function set_nodes(v) { if (v.length > 0) print(v[0]); }
function eventsProcessed() { f[f.length] = f.length; colors[3] = new SFColor(1, 1, 1); }
function shutdown() { image_changed = new SFImage(1, 1, 1, new MFInt32(255)); }
