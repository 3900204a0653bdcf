function set_pos(p, t) {
  var m = new VrmlMatrix();
  m.setTransform(p, new SFRotation(0, 0, 1, 1), new SFVec3f(2, 2, 2));
  var q = m.inverse().multRight(m);
  var tr = new SFVec3f(), ro = new SFRotation(), sc = new SFVec3f();
  q.getTransform(tr, ro, sc);
  pos_changed = m.multVecMatrix(p);
  var c2 = new SFColor(); c2.setHSV(120, 1, 1); c = c2; print(c.getHSV());
}
