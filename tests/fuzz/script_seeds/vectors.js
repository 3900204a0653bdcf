function set_fraction(f, t) {
  var v = new SFVec3f(f, 2 * f, 3);
  pos_changed = v.add(new SFVec3f(1, 0, 0)).normalize();
  rot_changed = new SFRotation(new SFVec3f(0, 1, 0), new SFVec3f(1, 0, 0)).slerp(new SFRotation(0, 0, 1, f), 0.5);
  points_changed = new MFVec3f(v, v.cross(pos_changed));
  text_changed = 'f=' + f + ' ' + c + ' ' + img;
}
