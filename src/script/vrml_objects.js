/*
 * vrml_objects.js -- ECMAScript definitions of the VRML97 Annex C.6 field
 * objects (SFColor, SFVec2f, SFVec3f, SFRotation, SFImage, SFNode, the nine
 * MF types and VrmlMatrix).
 *
 * Evaluated once, as a plain program, in every Script's global environment
 * (Duktape 2.7, so plain ES5 plus Proxy/Symbol/Object.setPrototypeOf).
 * Public: the 16 constructors, TRUE and FALSE.  Everything else that is
 * visible is named __vrml_* and is non-enumerable.  Globals defined here are
 * non-enumerable (like built-ins) so that enumerating the global object only
 * shows the script's own names.
 *
 * Contract with the C side (src/script/*.c):
 *  - Every prototype has a non-enumerable, non-writable __type string.
 *  - SF objects are plain objects with OWN data properties: SFColor r g b,
 *    SFVec2f x y, SFVec3f x y z, SFRotation x y z angle, SFImage x y comp
 *    array (array is an MFInt32).  Index access [0..n] is done by accessor
 *    properties on the prototypes.  C may make instances itself (empty
 *    object + prototype + own properties); no hidden per-instance state.
 *  - MF objects are Proxies whose target is the backing JS array (its
 *    prototype is set to the MF prototype, so instanceof works).
 *    mf.__backing returns that array; __vrml_mf(typeName, array) wraps an
 *    array C built (elements must already be of the right type).
 *    For MFColor/MFVec2f/MFVec3f/MFRotation, C must read the elements via a
 *    fresh get of mf.__backing (see "element views" below): that get applies
 *    pending writes made through element views.
 *  - SFNode objects are Proxies over C handles; __vrml_node(handle) returns
 *    the one proxy for a handle (cached), __vrml_node_forget(handle) drops
 *    it from the cache (optional, for C when a node dies).
 *    Hooks C provides: __vrml_node_get/_set/_string/_create; taken from the
 *    global object when this file runs (looked up at call time if absent).
 *
 * Decisions where Annex C is silent or ambiguous:
 *  - HSV: setHSV/getHSV use hue in degrees, [0, 360) (setHSV takes any h and
 *    reduces it modulo 360), saturation and value in [0, 1]; grey gives h 0,
 *    black gives s 0.  Inputs are not clamped.
 *  - a.multiply(b) is the quaternion product q_a * q_b, i.e. the rotation
 *    "first b, then a": a.multiply(b).multVec(v) == a.multVec(b.multVec(v)).
 *    multVec rotates vec by this rotation (right-handed about the axis).
 *    inverse() keeps the axis and negates the angle.  getAxis() returns the
 *    axis as stored (not normalised).  Results computed from quaternions have
 *    a unit axis and angle in [0, 2*pi]; the identity comes out as 0 0 1 0.
 *  - new SFRotation(from, to): parallel vectors (or a zero vector) give
 *    0 0 1 0; antiparallel gives angle pi about a unit axis perpendicular to
 *    from (from x the coordinate axis least aligned with from).
 *    new SFRotation(SFRotation) copies (extension).
 *  - slerp takes the shortest path; t === 0 returns a copy of this and
 *    t === 1 a copy of dest exactly; other t (even outside [0,1]) are
 *    computed.
 *  - Where an SF argument is expected, an SF of that type or a plain JS
 *    array of the right count of numbers is accepted.  Numeric arguments are
 *    coerced with Number(); a non-number whose Number() is NaN (e.g. 'x', an
 *    SF object, undefined for a required argument) throws a TypeError naming
 *    the method.  Missing constructor arguments take their defaults.
 *  - MF element views (the C.6.2 / C.7 copy rules).  Reading mf[i] of an
 *    MFColor/MFVec2f/MFVec3f/MFRotation returns a NEW plain SF object (a
 *    snapshot; two reads are never the same object).  Writes made through
 *    such a view are carried into the element lazily: the MF remembers the
 *    last 8 views handed out (with the values they were given), and every
 *    component a remembered view has changed is copied into its element
 *    before that element is read again, before the MF is printed or
 *    mf.__backing is read, and when the view is forgotten (8 reads later).
 *    So, as in C.7:  c = f[1]; f[1].y = 4;  leaves c at (3,1,2) (c is a
 *    snapshot) while f[1] becomes (3,4,2) (the write went through the second
 *    view); and the common  f[i].x = f[i].x + 1  works (the left view is
 *    still remembered after the right-hand read).  Only changed components
 *    are copied, so a stale view never overwrites newer values.  The price:
 *    a view kept in a variable and modified within the next 8 element reads
 *    of the same MF also changes the MF (c = f[1]; c.x = 9; changes f[1]);
 *    after 8 further reads, or once the element is replaced, it is a plain
 *    detached copy.  mf[i] = sf always stores a new copy.  No design can
 *    give both "f[1].y = 4 changes f" and "c = f[1]; c.y = 4 leaves f alone",
 *    since both begin with the same get of f[1].
 *    MFNode elements are references to the node (nodes are shared);
 *    numbers and strings are values.
 *  - MF conveniences: MF prototypes inherit Array.prototype, so push, pop,
 *    indexOf, join, forEach, slice, sort, splice ... work through the traps
 *    (with type checks on every store).  new MFx(array) with a single plain
 *    array argument of only numbers, for an SF element type, groups them:
 *    new MFVec3f([1,2,3, 4,5,6]) has two elements (extension).
 *    delete mf[i] resets element i to its default.  Setting length to
 *    anything but a non-negative integer throws a RangeError.
 *  - SFImage: a missing array gives x*y zero pixels; toString prints exactly
 *    x*y pixels (missing ones as 0, extra ignored), each masked to comp bytes
 *    and written as 0x + uppercase hex zero-padded to 2*comp digits
 *    (comp outside 1..4: plain hex, e.g. 0x0).
 *  - SFNode proxy get trap: '__type', '__node', 'toString' as the contract
 *    says; also 'valueOf' (returns the node itself, so that '' + node works)
 *    and symbol keys (undefined, so Duktape's ToPrimitive does not reach C);
 *    everything else goes to __vrml_node_get.  instanceof SFNode works.
 *  - VrmlMatrix: row-vector convention, p' = p * M, translation in row 3
 *    (m[3][0] is X).  m.multLeft(n) returns n * m; m.multRight(n) returns
 *    m * n (C.6.19: "the object multiplied by the passed matrix on the
 *    left/right").  setTransform builds T*C*R*SR*S*-SR*-C of 6.52, which in
 *    row-vector form is M = (-C)(-SR) S SR R C T; omitted/null arguments are
 *    the Transform defaults.  getTransform: translation = row 3, then
 *    Gram-Schmidt on rows 0..2 (shear dropped): scale = row lengths,
 *    rotation = the orthonormal rows; a negative determinant is put into
 *    scale.x; the matrix is first divided by m[3][3] when that is not 0 or 1;
 *    projection column ignored.  multVecMatrix = [x y z 1] * M,
 *    multMatrixVec = M * [x y z 1]^T, both divided by w when w is not 0.
 *    inverse() of a singular matrix returns the identity.  toString: four
 *    lines (one per row, '\n' between, no trailing newline), each four
 *    numbers separated by single spaces, numbers as JS writes them.
 *    new VrmlMatrix(m) with one VrmlMatrix or one array of 16 numbers
 *    copies (extension).
 *  - toString of SF objects: components joined by single spaces, numbers as
 *    JS writes them.  MF: '[' + elements joined by ', ' + ']', MFString
 *    elements in double quotes with " and \ backslash-escaped, null MFNode
 *    elements as NULL.
 */
(function (G) {
    'use strict';

    var defProp = Object.defineProperty;
    var hasSymbol = typeof Symbol === 'function';

    function hidden(obj, name, value) {
        defProp(obj, name, { value: value, writable: true, enumerable: false, configurable: true });
    }
    function setType(proto, name) {
        defProp(proto, '__type', { value: name, writable: false, enumerable: false, configurable: false });
    }
    function methods(proto, table) {
        for (var k in table) {
            if (Object.prototype.hasOwnProperty.call(table, k)) hidden(proto, k, table[k]);
        }
    }
    function exportGlobal(name, value) {
        hidden(G, name, value);
    }
    function privateKey(name) {
        return hasSymbol ? Symbol(name) : name;
    }

    /* ---------- argument helpers ---------- */

    /* Number() coercion; throws when a non-number coerces to NaN. */
    function num(v, what) {
        if (typeof v === 'number') return v;
        var n = Number(v);
        if (n !== n) throw new TypeError(what + ' must be a number');
        return n;
    }
    function optNum(v, dflt, what) {
        return v === undefined ? dflt : num(v, what);
    }
    function isObj(v) {
        return v !== null && typeof v === 'object';
    }
    function isPlainArray(v) {
        return Array.isArray(v) && v.__type === undefined;
    }

    var SFKEYS = {
        SFColor: ['r', 'g', 'b'],
        SFVec2f: ['x', 'y'],
        SFVec3f: ['x', 'y', 'z'],
        SFRotation: ['x', 'y', 'z', 'angle']
    };
    var SFCTOR = {};   /* filled below */

    /* An SF argument of the given type, or a plain array of the right
     * number of numbers (converted to an SF object). */
    function sfArg(v, type, what) {
        if (isObj(v)) {
            if (v.__type === type) return v;
            var keys = SFKEYS[type];
            if (keys && isPlainArray(v) && v.length === keys.length) {
                var o = Object.create(SFCTOR[type].prototype);
                for (var i = 0; i < keys.length; i++) o[keys[i]] = num(v[i], what + '[' + i + ']');
                return o;
            }
        }
        throw new TypeError(what + ' must be an ' + type);
    }
    function optSF(v, type, what) {
        return (v === undefined || v === null) ? null : sfArg(v, type, what);
    }

    /* Index accessors '0','1',... on an SF prototype. */
    function indexAccessors(proto, keys) {
        for (var i = 0; i < keys.length; i++) {
            (function (k) {
                defProp(proto, String(i), {
                    get: function () { return this[k]; },
                    set: function (v) { this[k] = v; },
                    enumerable: false,
                    configurable: false
                });
            })(keys[i]);
        }
    }

    /* ---------- SFColor ---------- */

    function SFColor(r, g, b) {
        if (!(this instanceof SFColor)) return new SFColor(r, g, b);
        this.r = typeof r === 'number' ? r : r === undefined ? 0 : num(r, 'SFColor constructor: r');
        this.g = typeof g === 'number' ? g : g === undefined ? 0 : num(g, 'SFColor constructor: g');
        this.b = typeof b === 'number' ? b : b === undefined ? 0 : num(b, 'SFColor constructor: b');
    }
    SFCTOR.SFColor = SFColor;
    setType(SFColor.prototype, 'SFColor');
    indexAccessors(SFColor.prototype, SFKEYS.SFColor);
    methods(SFColor.prototype, {
        /* h in degrees (any value, taken modulo 360), s and v in [0,1]. */
        setHSV: function (h, s, v) {
            h = num(h, 'SFColor.setHSV: h');
            s = num(s, 'SFColor.setHSV: s');
            v = num(v, 'SFColor.setHSV: v');
            h = h % 360;
            if (h < 0) h += 360;
            var hh = h / 60, i = Math.floor(hh), f = hh - i;
            var p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
            var r, g, b;
            switch (i % 6) {
            case 0: r = v; g = t; b = p; break;
            case 1: r = q; g = v; b = p; break;
            case 2: r = p; g = v; b = t; break;
            case 3: r = p; g = q; b = v; break;
            case 4: r = t; g = p; b = v; break;
            default: r = v; g = p; b = q; break;   /* 5, or NaN input */
            }
            this.r = r; this.g = g; this.b = b;
        },
        /* Returns [h, s, v]: h in [0,360) degrees, s and v in [0,1]. */
        getHSV: function () {
            var r = Number(this.r), g = Number(this.g), b = Number(this.b);
            var max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
            var h = 0, s = max > 0 ? d / max : 0;
            if (d > 0) {
                if (max === r) h = 60 * ((g - b) / d);
                else if (max === g) h = 60 * ((b - r) / d + 2);
                else h = 60 * ((r - g) / d + 4);
                if (h < 0) h += 360;
                if (h >= 360) h -= 360;
            }
            return [h, s, max];
        },
        toString: function () {
            return this.r + ' ' + this.g + ' ' + this.b;
        }
    });

    /* ---------- SFVec2f ---------- */

    function SFVec2f(x, y) {
        if (!(this instanceof SFVec2f)) return new SFVec2f(x, y);
        this.x = typeof x === 'number' ? x : x === undefined ? 0 : num(x, 'SFVec2f constructor: x');
        this.y = typeof y === 'number' ? y : y === undefined ? 0 : num(y, 'SFVec2f constructor: y');
    }
    SFCTOR.SFVec2f = SFVec2f;
    setType(SFVec2f.prototype, 'SFVec2f');
    indexAccessors(SFVec2f.prototype, SFKEYS.SFVec2f);
    methods(SFVec2f.prototype, {
        add: function (vec) {
            var v = sfArg(vec, 'SFVec2f', 'SFVec2f.add: argument');
            return new SFVec2f(this.x + v.x, this.y + v.y);
        },
        divide: function (n) {
            n = num(n, 'SFVec2f.divide: argument');
            return new SFVec2f(this.x / n, this.y / n);
        },
        dot: function (vec) {
            var v = sfArg(vec, 'SFVec2f', 'SFVec2f.dot: argument');
            return this.x * v.x + this.y * v.y;
        },
        length: function () {
            return Math.sqrt(this.x * this.x + this.y * this.y);
        },
        multiply: function (n) {
            n = num(n, 'SFVec2f.multiply: argument');
            return new SFVec2f(this.x * n, this.y * n);
        },
        normalize: function () {
            var l = Math.sqrt(this.x * this.x + this.y * this.y);
            return l > 0 ? new SFVec2f(this.x / l, this.y / l) : new SFVec2f(0, 0);
        },
        subtract: function (vec) {
            var v = sfArg(vec, 'SFVec2f', 'SFVec2f.subtract: argument');
            return new SFVec2f(this.x - v.x, this.y - v.y);
        },
        toString: function () {
            return this.x + ' ' + this.y;
        }
    });

    /* ---------- SFVec3f ---------- */

    function SFVec3f(x, y, z) {
        if (!(this instanceof SFVec3f)) return new SFVec3f(x, y, z);
        this.x = typeof x === 'number' ? x : x === undefined ? 0 : num(x, 'SFVec3f constructor: x');
        this.y = typeof y === 'number' ? y : y === undefined ? 0 : num(y, 'SFVec3f constructor: y');
        this.z = typeof z === 'number' ? z : z === undefined ? 0 : num(z, 'SFVec3f constructor: z');
    }
    SFCTOR.SFVec3f = SFVec3f;
    setType(SFVec3f.prototype, 'SFVec3f');
    indexAccessors(SFVec3f.prototype, SFKEYS.SFVec3f);
    methods(SFVec3f.prototype, {
        add: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFVec3f.add: argument');
            return new SFVec3f(this.x + v.x, this.y + v.y, this.z + v.z);
        },
        cross: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFVec3f.cross: argument');
            return new SFVec3f(this.y * v.z - this.z * v.y,
                               this.z * v.x - this.x * v.z,
                               this.x * v.y - this.y * v.x);
        },
        divide: function (n) {
            n = num(n, 'SFVec3f.divide: argument');
            return new SFVec3f(this.x / n, this.y / n, this.z / n);
        },
        dot: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFVec3f.dot: argument');
            return this.x * v.x + this.y * v.y + this.z * v.z;
        },
        length: function () {
            return Math.sqrt(this.x * this.x + this.y * this.y + this.z * this.z);
        },
        multiply: function (n) {
            n = num(n, 'SFVec3f.multiply: argument');
            return new SFVec3f(this.x * n, this.y * n, this.z * n);
        },
        negate: function () {
            return new SFVec3f(-this.x, -this.y, -this.z);
        },
        normalize: function () {
            var l = Math.sqrt(this.x * this.x + this.y * this.y + this.z * this.z);
            return l > 0 ? new SFVec3f(this.x / l, this.y / l, this.z / l) : new SFVec3f(0, 0, 0);
        },
        subtract: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFVec3f.subtract: argument');
            return new SFVec3f(this.x - v.x, this.y - v.y, this.z - v.z);
        },
        toString: function () {
            return this.x + ' ' + this.y + ' ' + this.z;
        }
    });

    /* ---------- SFRotation ---------- */

    /* Unit quaternion [x, y, z, w] of a rotation-like object. */
    function quatOf(r) {
        var x = Number(r.x), y = Number(r.y), z = Number(r.z), a = Number(r.angle);
        var l = Math.sqrt(x * x + y * y + z * z);
        if (!(l > 0)) return [0, 0, 0, 1];
        var s = Math.sin(a / 2) / l;
        return [x * s, y * s, z * s, Math.cos(a / 2)];
    }
    /* SFRotation of a (not necessarily unit) quaternion. */
    function rotOfQuat(q) {
        var x = q[0], y = q[1], z = q[2], w = q[3];
        var vl = Math.sqrt(x * x + y * y + z * z);
        if (!(vl > 1e-12 * Math.sqrt(vl * vl + w * w))) return new SFRotation(0, 0, 1, 0);
        return new SFRotation(x / vl, y / vl, z / vl, 2 * Math.atan2(vl, w));
    }
    function quatMul(a, b) {
        return [a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
                a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
                a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
                a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
    }
    /* Fill rot (own x,y,z,angle) with the rotation taking from to to. */
    function fromTo(rot, f, t) {
        var fx = Number(f.x), fy = Number(f.y), fz = Number(f.z);
        var tx = Number(t.x), ty = Number(t.y), tz = Number(t.z);
        var fl = Math.sqrt(fx * fx + fy * fy + fz * fz), tl = Math.sqrt(tx * tx + ty * ty + tz * tz);
        rot.x = 0; rot.y = 0; rot.z = 1; rot.angle = 0;
        if (!(fl > 0) || !(tl > 0)) return;
        fx /= fl; fy /= fl; fz /= fl; tx /= tl; ty /= tl; tz /= tl;
        var cx = fy * tz - fz * ty, cy = fz * tx - fx * tz, cz = fx * ty - fy * tx;
        var s = Math.sqrt(cx * cx + cy * cy + cz * cz), d = fx * tx + fy * ty + fz * tz;
        if (s > 1e-12) {
            rot.x = cx / s; rot.y = cy / s; rot.z = cz / s; rot.angle = Math.atan2(s, d);
            return;
        }
        if (d > 0) return;   /* parallel: identity */
        /* antiparallel: pi about from x (axis least aligned with from) */
        var ax = Math.abs(fx), ay = Math.abs(fy), az = Math.abs(fz);
        var ex = 0, ey = 0, ez = 0;
        if (ax <= ay && ax <= az) ex = 1; else if (ay <= az) ey = 1; else ez = 1;
        cx = fy * ez - fz * ey; cy = fz * ex - fx * ez; cz = fx * ey - fy * ex;
        s = Math.sqrt(cx * cx + cy * cy + cz * cz);
        rot.x = cx / s; rot.y = cy / s; rot.z = cz / s; rot.angle = Math.PI;
    }

    function SFRotation(a, b, c, d) {
        if (!(this instanceof SFRotation)) return new SFRotation(a, b, c, d);
        if (isObj(a)) {
            if (a.__type === 'SFRotation') {
                this.x = Number(a.x); this.y = Number(a.y); this.z = Number(a.z);
                this.angle = Number(a.angle);
                return;
            }
            var axis = sfArg(a, 'SFVec3f', 'SFRotation constructor: first argument');
            if (isObj(b)) {
                fromTo(this, axis, sfArg(b, 'SFVec3f', 'SFRotation constructor: second argument'));
                return;
            }
            this.x = Number(axis.x); this.y = Number(axis.y); this.z = Number(axis.z);
            this.angle = typeof b === 'number' ? b : b === undefined ? 0 : num(b, 'SFRotation constructor: angle');
            return;
        }
        this.x = typeof a === 'number' ? a : a === undefined ? 0 : num(a, 'SFRotation constructor: x');
        this.y = b === undefined ? 1 : num(b, 'SFRotation constructor: y');
        this.z = typeof c === 'number' ? c : c === undefined ? 0 : num(c, 'SFRotation constructor: z');
        this.angle = typeof d === 'number' ? d : d === undefined ? 0 : num(d, 'SFRotation constructor: angle');
    }
    SFCTOR.SFRotation = SFRotation;
    setType(SFRotation.prototype, 'SFRotation');
    indexAccessors(SFRotation.prototype, SFKEYS.SFRotation);
    methods(SFRotation.prototype, {
        getAxis: function () {
            return new SFVec3f(this.x, this.y, this.z);
        },
        inverse: function () {
            return new SFRotation(this.x, this.y, this.z, -this.angle);
        },
        /* q_this * q_rot: apply rot first, then this. */
        multiply: function (rot) {
            var r = sfArg(rot, 'SFRotation', 'SFRotation.multiply: argument');
            return rotOfQuat(quatMul(quatOf(this), quatOf(r)));
        },
        multVec: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFRotation.multVec: argument');
            var vx = Number(v.x), vy = Number(v.y), vz = Number(v.z);
            var x = Number(this.x), y = Number(this.y), z = Number(this.z), a = Number(this.angle);
            var l = Math.sqrt(x * x + y * y + z * z);
            if (!(l > 0)) return new SFVec3f(vx, vy, vz);
            x /= l; y /= l; z /= l;
            var c = Math.cos(a), s = Math.sin(a), k = (x * vx + y * vy + z * vz) * (1 - c);
            return new SFVec3f(vx * c + (y * vz - z * vy) * s + x * k,
                               vy * c + (z * vx - x * vz) * s + y * k,
                               vz * c + (x * vy - y * vx) * s + z * k);
        },
        setAxis: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'SFRotation.setAxis: argument');
            this.x = Number(v.x); this.y = Number(v.y); this.z = Number(v.z);
        },
        slerp: function (dest, t) {
            var d = sfArg(dest, 'SFRotation', 'SFRotation.slerp: dest');
            t = num(t, 'SFRotation.slerp: t');
            if (t === 0) return new SFRotation(this);
            if (t === 1) return new SFRotation(d);
            var a = quatOf(this), b = quatOf(d);
            var dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
            if (dot < 0) { b = [-b[0], -b[1], -b[2], -b[3]]; dot = -dot; }
            var k0, k1;
            if (dot > 0.9999999) {
                k0 = 1 - t; k1 = t;
            } else {
                var th = Math.acos(dot), st = Math.sin(th);
                k0 = Math.sin((1 - t) * th) / st;
                k1 = Math.sin(t * th) / st;
            }
            return rotOfQuat([k0 * a[0] + k1 * b[0], k0 * a[1] + k1 * b[1],
                              k0 * a[2] + k1 * b[2], k0 * a[3] + k1 * b[3]]);
        },
        toString: function () {
            return this.x + ' ' + this.y + ' ' + this.z + ' ' + this.angle;
        }
    });

    /* ---------- MF objects ---------- */

    var MFT = {};                          /* type name -> descriptor */
    var RING = privateKey('__vrml_ring');  /* backing[RING]: remembered views */
    var RING_MAX = 8;

    function toIndex(key) {
        if (typeof key === 'number') {
            return (key >= 0 && key < 4294967295 && key === Math.floor(key)) ? key : -1;
        }
        if (typeof key === 'string') {
            var c = key.charCodeAt(0);
            if (c >= 48 && c <= 57) {
                var n = key >>> 0;
                if (n !== 4294967295 && String(n) === key) return n;
            }
        }
        return -1;
    }

    /* Remembered views: backing[RING] is a circular buffer of RING_MAX
     * slots, each null or an entry [view, index, element, snap0, snap1, ...]
     * (the values the view was given, or last copied).  Slot RING_MAX holds
     * the next slot to use.  A view's changed components are copied into its
     * element when that index is read again, when the whole array is read
     * (__backing, toString) and when its slot is reused. */
    function flushEntry(b, en, keys) {
        var e = en[2];
        if (b[en[1]] !== e) return;   /* element replaced or removed: view detached */
        var v = en[0];
        for (var k = 0; k < keys.length; k++) {
            var val = v[keys[k]];
            if (val !== en[3 + k]) {
                en[3 + k] = val;
                e[keys[k]] = typeof val === 'number' ? val : Number(val);
            }
        }
    }
    function flush(b, keys) {
        var r = b[RING];
        if (!r) return;
        for (var j = 0; j < RING_MAX; j++) if (r[j] !== null) flushEntry(b, r[j], keys);
    }

    function mfView(T, b, i) {
        var keys = T.keys, r = b[RING], j, en;
        if (!r) {
            r = [];
            for (j = 0; j < RING_MAX; j++) r[j] = null;
            r[RING_MAX] = 0;
            defProp(b, RING, { value: r, writable: true, enumerable: false, configurable: true });
        } else {
            for (j = 0; j < RING_MAX; j++) {
                en = r[j];
                if (en !== null && en[1] === i) flushEntry(b, en, keys);
            }
        }
        var e = b[i];
        if (!isObj(e)) { e = T.dflt(); b[i] = e; }   /* defensive: bad C data */
        var v = Object.create(T.sfProto), nk = keys.length;
        if (nk === 3) {
            var k0 = keys[0], k1 = keys[1], k2 = keys[2];
            var a0 = e[k0], a1 = e[k1], a2 = e[k2];
            v[k0] = a0; v[k1] = a1; v[k2] = a2;
            en = [v, i, e, a0, a1, a2];
        } else {
            en = [v, i, e];
            for (var k = 0; k < nk; k++) {
                var val = e[keys[k]];
                v[keys[k]] = val;
                en.push(val);
            }
        }
        j = r[RING_MAX];
        if (r[j] !== null) flushEntry(b, r[j], keys);   /* evicted: last chance */
        r[j] = en;
        r[RING_MAX] = (j + 1) % RING_MAX;
        return v;
    }

    function mfGrow(T, b, n) {
        for (var i = b.length; i < n; i++) b[i] = T.dflt();
    }

    function mfSetLength(T, b, v) {
        var n = Number(v);
        if (!(n >= 0) || n !== Math.floor(n) || n > 4294967295) {
            throw new RangeError(T.name + ': length must be a non-negative integer');
        }
        if (n < b.length) b.length = n; else mfGrow(T, b, n);
    }

    function mfBacking(obj) {
        var b = obj.__backing;
        if (Array.isArray(b)) return b;
        if (Array.isArray(obj)) return obj;   /* called on a raw backing array */
        throw new TypeError('not an MF object');
    }

    function makeHandler(T) {
        var sf = T.kind === 'sf';
        return {
            get: function (b, key) {
                var i = toIndex(key);
                if (i >= 0) {
                    if (i >= b.length) return undefined;
                    return sf ? mfView(T, b, i) : b[i];
                }
                if (key === '__backing') { if (sf) flush(b, T.keys); return b; }
                if (key === '__type') return T.name;
                return b[key];
            },
            set: function (b, key, value) {
                var i = toIndex(key);
                if (i >= 0) {
                    var e = T.conv(value);
                    if (i > b.length) mfGrow(T, b, i);
                    b[i] = e;
                    return true;
                }
                if (key === 'length') { mfSetLength(T, b, value); return true; }
                if (key === '__backing' || key === '__type' || key === RING) {
                    throw new TypeError(T.name + ': ' + String(key) + ' is read-only');
                }
                b[key] = value;
                return true;
            },
            deleteProperty: function (b, key) {
                var i = toIndex(key);
                if (i >= 0) { if (i < b.length) b[i] = T.dflt(); return true; }
                if (key === 'length' || key === RING) return false;
                return delete b[key];
            }
        };
    }

    function mfWrap(T, b) {
        Object.setPrototypeOf(b, T.proto);
        return new Proxy(b, T.handler);
    }

    /* Shared body of the nine MF constructors. */
    function mfConstruct(T, args) {
        var src = args, n, i, b = [];
        if (args.length === 1 && isObj(args[0])) {
            var a0 = args[0], t0 = a0.__type;
            if (typeof t0 === 'string' && t0.charAt(0) === 'M' && t0.charAt(1) === 'F') {
                src = a0.__backing;
            } else if (t0 === undefined && Array.isArray(a0)) {
                src = a0;
                var nk = T.kind === 'sf' ? T.keys.length : 0;
                if (nk && a0.length > 0 && a0.length % nk === 0) {
                    for (i = 0; i < a0.length && typeof a0[i] === 'number'; i++) { /* scan */ }
                    if (i === a0.length) {   /* flat numbers: group them */
                        for (i = 0; i < a0.length; i += nk) b.push(T.conv(a0.slice(i, i + nk)));
                        return mfWrap(T, b);
                    }
                }
            }
        }
        n = src.length;
        for (i = 0; i < n; i++) b[i] = T.conv(src[i]);
        return mfWrap(T, b);
    }

    function fmtNumber(v) { return String(v); }

    function defineMF(name, ctor, kind, elemType) {
        var T = { name: name, kind: kind, proto: Object.create(Array.prototype) };
        var what = name + ' element';
        if (kind === 'sf') {
            var keys = SFKEYS[elemType], C = SFCTOR[elemType], nk = keys.length;
            T.keys = keys;
            T.sfProto = C.prototype;
            T.dflt = elemType === 'SFRotation' ? function () { return new SFRotation(0, 0, 1, 0); }
                                                : function () { return new C(); };
            T.conv = function (v) {
                var o, k;
                if (isObj(v)) {
                    if (v.__type === elemType) {
                        o = Object.create(C.prototype);
                        for (k = 0; k < nk; k++) o[keys[k]] = Number(v[keys[k]]);
                        return o;
                    }
                    if (isPlainArray(v) && v.length === nk) {
                        o = Object.create(C.prototype);
                        for (k = 0; k < nk; k++) o[keys[k]] = num(v[k], what + ' component');
                        return o;
                    }
                }
                throw new TypeError(name + ' element must be an ' + elemType);
            };
            T.fmt = function (e) {
                var s = String(e[keys[0]]);
                for (var k = 1; k < nk; k++) s += ' ' + e[keys[k]];
                return s;
            };
        } else if (kind === 'float') {
            T.dflt = function () { return 0; };
            T.conv = function (v) { return num(v, what); };
            T.fmt = fmtNumber;
        } else if (kind === 'int') {
            T.dflt = function () { return 0; };
            T.conv = function (v) { return num(v, what) | 0; };
            T.fmt = fmtNumber;
        } else if (kind === 'str') {
            T.dflt = function () { return ''; };
            T.conv = function (v) { return String(v); };
            T.fmt = function (e) { return '"' + String(e).replace(/(["\\])/g, '\\$1') + '"'; };
        } else { /* node */
            T.dflt = function () { return null; };
            T.conv = function (v) {
                if (v === null) return null;
                if (isObj(v) && v.__type === 'SFNode') return v;
                throw new TypeError(name + ' element must be an SFNode or null');
            };
            T.fmt = function (e) { return e === null || e === undefined ? 'NULL' : String(e); };
        }
        T.handler = makeHandler(T);
        hidden(T.proto, 'constructor', ctor);
        setType(T.proto, name);
        methods(T.proto, {
            toString: function () {
                var b = mfBacking(this), parts = [];
                if (T.kind === 'sf') flush(b, T.keys);
                for (var i = 0; i < b.length; i++) parts.push(T.fmt(b[i]));
                return '[' + parts.join(', ') + ']';
            }
        });
        ctor.prototype = T.proto;
        MFT[name] = T;
        return T;
    }

    function MFColor() { return mfConstruct(MFT.MFColor, arguments); }
    function MFFloat() { return mfConstruct(MFT.MFFloat, arguments); }
    function MFInt32() { return mfConstruct(MFT.MFInt32, arguments); }
    function MFNode() { return mfConstruct(MFT.MFNode, arguments); }
    function MFRotation() { return mfConstruct(MFT.MFRotation, arguments); }
    function MFString() { return mfConstruct(MFT.MFString, arguments); }
    function MFTime() { return mfConstruct(MFT.MFTime, arguments); }
    function MFVec2f() { return mfConstruct(MFT.MFVec2f, arguments); }
    function MFVec3f() { return mfConstruct(MFT.MFVec3f, arguments); }
    defineMF('MFColor', MFColor, 'sf', 'SFColor');
    defineMF('MFFloat', MFFloat, 'float');
    defineMF('MFInt32', MFInt32, 'int');
    defineMF('MFNode', MFNode, 'node');
    defineMF('MFRotation', MFRotation, 'sf', 'SFRotation');
    defineMF('MFString', MFString, 'str');
    defineMF('MFTime', MFTime, 'float');
    defineMF('MFVec2f', MFVec2f, 'sf', 'SFVec2f');
    defineMF('MFVec3f', MFVec3f, 'sf', 'SFVec3f');

    /* C: wrap an array it built (elements already of the right type). */
    function __vrml_mf(typeName, backing) {
        var T = MFT[typeName];
        if (!T) throw new TypeError('__vrml_mf: unknown MF type ' + typeName);
        if (!Array.isArray(backing) || isObj(backing) && backing.__backing !== undefined) {
            throw new TypeError('__vrml_mf: backing must be a plain array');
        }
        return mfWrap(T, backing);
    }

    /* ---------- SFImage ---------- */

    function SFImage(x, y, comp, array) {
        if (!(this instanceof SFImage)) return new SFImage(x, y, comp, array);
        this.x = optNum(x, 0, 'SFImage constructor: x');
        this.y = optNum(y, 0, 'SFImage constructor: y');
        this.comp = optNum(comp, 0, 'SFImage constructor: comp');
        if (array === undefined || array === null) {
            var n = Math.floor(this.x) * Math.floor(this.y), b = [];
            for (var i = 0; i < n; i++) b[i] = 0;
            this.array = mfWrap(MFT.MFInt32, b);
        } else if (isObj(array) && (Array.isArray(array) || typeof array.__type === 'string')) {
            this.array = mfConstruct(MFT.MFInt32, [array]);
        } else {
            throw new TypeError('SFImage constructor: array must be an MFInt32');
        }
    }
    setType(SFImage.prototype, 'SFImage');
    function hexPixel(v, comp) {
        var u = (Number(v) | 0) >>> 0, digits;
        if (comp >= 1 && comp <= 4) {
            digits = 2 * comp;
            if (comp < 4) u = u & ((1 << (8 * comp)) - 1);
        } else {
            digits = 1;
        }
        var h = u.toString(16).toUpperCase();
        while (h.length < digits) h = '0' + h;
        return '0x' + h;
    }
    methods(SFImage.prototype, {
        toString: function () {
            var x = Number(this.x), y = Number(this.y), comp = Math.floor(Number(this.comp));
            var n = Math.floor(x) * Math.floor(y), a = this.array, b = [];
            if (isObj(a)) b = Array.isArray(a.__backing) ? a.__backing : (Array.isArray(a) ? a : []);
            var s = this.x + ' ' + this.y + ' ' + this.comp;
            for (var i = 0; i < n; i++) s += ' ' + hexPixel(i < b.length ? b[i] : 0, comp);
            return s;
        }
    });

    /* ---------- SFNode ---------- */

    var NODE_H = privateKey('__vrml_node_handle');
    var nodeCache = Object.create(null);
    /* C installs the hooks before this file runs; take them now (so a
     * script's own globals cannot replace them), else look them up late. */
    var hookGet = G.__vrml_node_get, hookSet = G.__vrml_node_set;
    var hookString = G.__vrml_node_string, hookCreate = G.__vrml_node_create;

    function nodeToString() {
        var h = isObj(this) ? this.__node : undefined;
        if (h === undefined) throw new TypeError('SFNode.toString: not an SFNode');
        return (hookString || G.__vrml_node_string)(h);
    }
    function nodeValueOf() { return this; }

    var nodeHandler = {
        get: function (t, key) {
            if (typeof key !== 'string') {
                if (typeof key !== 'number') return undefined;   /* symbols */
                key = String(key);
            }
            switch (key) {
            case '__type': return 'SFNode';
            case '__node': return t[NODE_H];
            case 'toString': return nodeToString;
            case 'valueOf': return nodeValueOf;
            }
            return (hookGet || G.__vrml_node_get)(t[NODE_H], key);
        },
        set: function (t, key, value) {
            if (typeof key !== 'string') {
                if (typeof key !== 'number') throw new TypeError('SFNode: invalid property key');
                key = String(key);
            }
            (hookSet || G.__vrml_node_set)(t[NODE_H], key, value);
            return true;
        }
    };

    function __vrml_node(handle) {
        if (handle === null || handle === undefined) return null;
        var p = nodeCache[handle];
        if (p) return p;
        var t = Object.create(SFNode.prototype);
        defProp(t, NODE_H, { value: handle, writable: false, enumerable: false, configurable: false });
        p = new Proxy(t, nodeHandler);
        nodeCache[handle] = p;
        return p;
    }
    function __vrml_node_forget(handle) {
        delete nodeCache[handle];
    }

    function SFNode(vrmlString) {
        if (typeof vrmlString !== 'string') {
            throw new TypeError('SFNode constructor: argument must be a String containing a VRML node');
        }
        var h = (hookCreate || G.__vrml_node_create)(vrmlString);
        if (h === null || h === undefined) throw new Error('SFNode constructor: no node created');
        return __vrml_node(h);
    }
    setType(SFNode.prototype, 'SFNode');

    /* ---------- VrmlMatrix ---------- */

    function identityRows() {
        return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    }
    function rowsOf(m, what) {
        if (!isObj(m) || m.__type !== 'VrmlMatrix') throw new TypeError(what + ' must be a VrmlMatrix');
        var r = [];
        for (var i = 0; i < 4; i++) {
            var row = m[i];
            if (!isObj(row)) throw new TypeError(what + ': row ' + i + ' is not an array');
            r.push([Number(row[0]), Number(row[1]), Number(row[2]), Number(row[3])]);
        }
        return r;
    }
    function setRows(m, r) {
        m[0] = r[0]; m[1] = r[1]; m[2] = r[2]; m[3] = r[3];
        return m;
    }
    function newMatrix(r) {
        return setRows(Object.create(VrmlMatrix.prototype), r);
    }
    function mul(a, b) {
        var r = [], i, j;
        for (i = 0; i < 4; i++) {
            var ai = a[i], row = [];
            for (j = 0; j < 4; j++) {
                row.push(ai[0] * b[0][j] + ai[1] * b[1][j] + ai[2] * b[2][j] + ai[3] * b[3][j]);
            }
            r.push(row);
        }
        return r;
    }
    function translateRows(x, y, z) {
        var r = identityRows();
        r[3][0] = x; r[3][1] = y; r[3][2] = z;
        return r;
    }
    /* Row-vector rotation matrix (transpose of the column-vector one). */
    function rotateRows(x, y, z, a) {
        var l = Math.sqrt(x * x + y * y + z * z);
        if (!(l > 0)) return identityRows();
        x /= l; y /= l; z /= l;
        var c = Math.cos(a), s = Math.sin(a), t = 1 - c;
        return [[t * x * x + c, t * x * y + s * z, t * x * z - s * y, 0],
                [t * x * y - s * z, t * y * y + c, t * y * z + s * x, 0],
                [t * x * z + s * y, t * y * z - s * x, t * z * z + c, 0],
                [0, 0, 0, 1]];
    }
    function invertRows(m) {
        var a = [], i, j, k;
        for (i = 0; i < 4; i++) {
            a.push(m[i].slice(0, 4).concat(i === 0 ? [1, 0, 0, 0] : i === 1 ? [0, 1, 0, 0] :
                                           i === 2 ? [0, 0, 1, 0] : [0, 0, 0, 1]));
        }
        var big = 0;
        for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) big = Math.max(big, Math.abs(m[i][j]));
        if (!(big > 0) || big === Infinity) return null;
        for (k = 0; k < 4; k++) {
            var p = k;
            for (i = k + 1; i < 4; i++) if (Math.abs(a[i][k]) > Math.abs(a[p][k])) p = i;
            if (!(Math.abs(a[p][k]) > 1e-14 * big)) return null;
            if (p !== k) { var tmp = a[p]; a[p] = a[k]; a[k] = tmp; }
            var piv = a[k][k];
            for (j = 0; j < 8; j++) a[k][j] /= piv;
            for (i = 0; i < 4; i++) {
                if (i === k) continue;
                var f = a[i][k];
                if (f !== 0) for (j = 0; j < 8; j++) a[i][j] -= f * a[k][j];
            }
        }
        return [a[0].slice(4), a[1].slice(4), a[2].slice(4), a[3].slice(4)];
    }

    function VrmlMatrix() {
        var n = arguments.length, i, r;
        if (!(this instanceof VrmlMatrix)) {
            var o = Object.create(VrmlMatrix.prototype);
            VrmlMatrix.apply(o, arguments);
            return o;
        }
        if (n === 0) {
            r = identityRows();
        } else if (n === 16) {
            r = [[], [], [], []];
            for (i = 0; i < 16; i++) r[i >> 2].push(num(arguments[i], 'VrmlMatrix constructor: f' + ((i >> 2) + 1) + ((i & 3) + 1)));
        } else if (n === 1 && isObj(arguments[0]) && arguments[0].__type === 'VrmlMatrix') {
            r = rowsOf(arguments[0], 'VrmlMatrix constructor: argument');
        } else if (n === 1 && isPlainArray(arguments[0]) && arguments[0].length === 16) {
            r = [[], [], [], []];
            for (i = 0; i < 16; i++) r[i >> 2].push(num(arguments[0][i], 'VrmlMatrix constructor: element ' + i));
        } else {
            throw new TypeError('VrmlMatrix constructor: expected no arguments or 16 numbers');
        }
        setRows(this, r);
    }
    setType(VrmlMatrix.prototype, 'VrmlMatrix');
    methods(VrmlMatrix.prototype, {
        setTransform: function (translation, rotation, scale, scaleOrientation, center) {
            var T = optSF(translation, 'SFVec3f', 'VrmlMatrix.setTransform: translation');
            var R = optSF(rotation, 'SFRotation', 'VrmlMatrix.setTransform: rotation');
            var S = optSF(scale, 'SFVec3f', 'VrmlMatrix.setTransform: scale');
            var SR = optSF(scaleOrientation, 'SFRotation', 'VrmlMatrix.setTransform: scaleOrientation');
            var C = optSF(center, 'SFVec3f', 'VrmlMatrix.setTransform: center');
            /* p' = p * (-C)(-SR) S SR R C T  (row-vector form of 6.52) */
            var m = identityRows();
            if (C) m = translateRows(-C.x, -C.y, -C.z);
            if (S) {
                if (SR) m = mul(m, rotateRows(Number(SR.x), Number(SR.y), Number(SR.z), -Number(SR.angle)));
                var s = identityRows();
                s[0][0] = Number(S.x); s[1][1] = Number(S.y); s[2][2] = Number(S.z);
                m = mul(m, s);
                if (SR) m = mul(m, rotateRows(Number(SR.x), Number(SR.y), Number(SR.z), Number(SR.angle)));
            }
            if (R) m = mul(m, rotateRows(Number(R.x), Number(R.y), Number(R.z), Number(R.angle)));
            if (C) m = mul(m, translateRows(Number(C.x), Number(C.y), Number(C.z)));
            if (T) m = mul(m, translateRows(Number(T.x), Number(T.y), Number(T.z)));
            setRows(this, m);
        },
        getTransform: function (translation, rotation, scale) {
            var T = optSF(translation, 'SFVec3f', 'VrmlMatrix.getTransform: translation');
            var R = optSF(rotation, 'SFRotation', 'VrmlMatrix.getTransform: rotation');
            var S = optSF(scale, 'SFVec3f', 'VrmlMatrix.getTransform: scale');
            var m = rowsOf(this, 'VrmlMatrix.getTransform: this'), i, j;
            var w = m[3][3];
            if (w !== 0 && w !== 1) for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) m[i][j] /= w;
            if (T) { T.x = m[3][0]; T.y = m[3][1]; T.z = m[3][2]; }
            if (!R && !S) return;
            /* Gram-Schmidt on the rows of the upper 3x3, skipping null rows */
            var rows = [m[0].slice(0, 3), m[1].slice(0, 3), m[2].slice(0, 3)];
            var sc = [0, 0, 0], ok = [false, false, false], basis = [], big = 0;
            for (i = 0; i < 3; i++) big = Math.max(big, Math.sqrt(dot3(rows[i], rows[i])));
            for (i = 0; i < 3; i++) {
                var v = rows[i];
                for (j = 0; j < basis.length; j++) {
                    var d = dot3(v, basis[j]);
                    v = [v[0] - d * basis[j][0], v[1] - d * basis[j][1], v[2] - d * basis[j][2]];
                }
                var l = Math.sqrt(dot3(v, v));
                if (l > 1e-12 * big) {
                    sc[i] = l; ok[i] = true;
                    rows[i] = [v[0] / l, v[1] / l, v[2] / l];
                    basis.push(rows[i]);
                }
            }
            if (basis.length === 0) {
                rows = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
            } else if (basis.length === 1) {
                for (i = 0; ok[i] === false; i++) { /* find the good row */ }
                var u = rows[i], ax = Math.abs(u[0]), ay = Math.abs(u[1]), az = Math.abs(u[2]);
                var e = (ax <= ay && ax <= az) ? [1, 0, 0] : (ay <= az ? [0, 1, 0] : [0, 0, 1]);
                var p = cross3(u, e), pl = Math.sqrt(dot3(p, p));
                p = [p[0] / pl, p[1] / pl, p[2] / pl];
                rows[(i + 1) % 3] = p;
                rows[(i + 2) % 3] = cross3(u, p);
            } else if (basis.length === 2) {
                for (i = 0; ok[i]; i++) { /* find the null row */ }
                rows[i] = cross3(rows[(i + 1) % 3], rows[(i + 2) % 3]);
            } else if (dot3(cross3(rows[0], rows[1]), rows[2]) < 0) {
                sc[0] = -sc[0];
                rows[0] = [-rows[0][0], -rows[0][1], -rows[0][2]];
            }
            if (S) { S.x = sc[0]; S.y = sc[1]; S.z = sc[2]; }
            if (R) {
                var q = quatOfRows(rows), rr = rotOfQuat(q);
                R.x = rr.x; R.y = rr.y; R.z = rr.z; R.angle = rr.angle;
            }
        },
        inverse: function () {
            var r = invertRows(rowsOf(this, 'VrmlMatrix.inverse: this'));
            return newMatrix(r || identityRows());
        },
        transpose: function () {
            var m = rowsOf(this, 'VrmlMatrix.transpose: this'), r = [[], [], [], []];
            for (var i = 0; i < 4; i++) for (var j = 0; j < 4; j++) r[j][i] = m[i][j];
            return newMatrix(r);
        },
        /* matrix * this */
        multLeft: function (matrix) {
            return newMatrix(mul(rowsOf(matrix, 'VrmlMatrix.multLeft: argument'),
                                 rowsOf(this, 'VrmlMatrix.multLeft: this')));
        },
        /* this * matrix */
        multRight: function (matrix) {
            return newMatrix(mul(rowsOf(this, 'VrmlMatrix.multRight: this'),
                                 rowsOf(matrix, 'VrmlMatrix.multRight: argument')));
        },
        /* [x y z 1] * this, divided by w */
        multVecMatrix: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'VrmlMatrix.multVecMatrix: argument');
            var m = rowsOf(this, 'VrmlMatrix.multVecMatrix: this');
            var x = Number(v.x), y = Number(v.y), z = Number(v.z), r = [0, 0, 0, 0];
            for (var j = 0; j < 4; j++) r[j] = x * m[0][j] + y * m[1][j] + z * m[2][j] + m[3][j];
            return homog(r);
        },
        /* this * [x y z 1]^T, divided by w */
        multMatrixVec: function (vec) {
            var v = sfArg(vec, 'SFVec3f', 'VrmlMatrix.multMatrixVec: argument');
            var m = rowsOf(this, 'VrmlMatrix.multMatrixVec: this');
            var x = Number(v.x), y = Number(v.y), z = Number(v.z), r = [0, 0, 0, 0];
            for (var i = 0; i < 4; i++) r[i] = m[i][0] * x + m[i][1] * y + m[i][2] * z + m[i][3];
            return homog(r);
        },
        toString: function () {
            var lines = [];
            for (var i = 0; i < 4; i++) {
                var row = this[i];
                lines.push(isObj(row) ? row[0] + ' ' + row[1] + ' ' + row[2] + ' ' + row[3] : String(row));
            }
            return lines.join('\n');
        }
    });
    function homog(r) {
        var w = r[3];
        if (w !== 0 && w !== 1) return new SFVec3f(r[0] / w, r[1] / w, r[2] / w);
        return new SFVec3f(r[0], r[1], r[2]);
    }
    function dot3(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
    function cross3(a, b) {
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    }
    /* Quaternion of an orthonormal row-vector rotation matrix (3x3 rows);
     * R[i][j] of the column-vector matrix is rows[j][i]. */
    function quatOfRows(rows) {
        function R(i, j) { return rows[j][i]; }
        var tr = R(0, 0) + R(1, 1) + R(2, 2), s;
        if (tr > 0) {
            s = 0.5 / Math.sqrt(tr + 1);
            return [(R(2, 1) - R(1, 2)) * s, (R(0, 2) - R(2, 0)) * s, (R(1, 0) - R(0, 1)) * s, 0.25 / s];
        }
        if (R(0, 0) > R(1, 1) && R(0, 0) > R(2, 2)) {
            s = 2 * Math.sqrt(1 + R(0, 0) - R(1, 1) - R(2, 2));
            return [0.25 * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s, (R(2, 1) - R(1, 2)) / s];
        }
        if (R(1, 1) > R(2, 2)) {
            s = 2 * Math.sqrt(1 + R(1, 1) - R(0, 0) - R(2, 2));
            return [(R(0, 1) + R(1, 0)) / s, 0.25 * s, (R(1, 2) + R(2, 1)) / s, (R(0, 2) - R(2, 0)) / s];
        }
        s = 2 * Math.sqrt(1 + R(2, 2) - R(0, 0) - R(1, 1));
        return [(R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, 0.25 * s, (R(1, 0) - R(0, 1)) / s];
    }

    /* ---------- globals ---------- */

    exportGlobal('SFColor', SFColor);
    exportGlobal('SFVec2f', SFVec2f);
    exportGlobal('SFVec3f', SFVec3f);
    exportGlobal('SFRotation', SFRotation);
    exportGlobal('SFImage', SFImage);
    exportGlobal('SFNode', SFNode);
    exportGlobal('MFColor', MFColor);
    exportGlobal('MFFloat', MFFloat);
    exportGlobal('MFInt32', MFInt32);
    exportGlobal('MFNode', MFNode);
    exportGlobal('MFRotation', MFRotation);
    exportGlobal('MFString', MFString);
    exportGlobal('MFTime', MFTime);
    exportGlobal('MFVec2f', MFVec2f);
    exportGlobal('MFVec3f', MFVec3f);
    exportGlobal('VrmlMatrix', VrmlMatrix);
    defProp(G, 'TRUE', { value: true, writable: false, enumerable: false, configurable: true });
    defProp(G, 'FALSE', { value: false, writable: false, enumerable: false, configurable: true });
    exportGlobal('__vrml_mf', __vrml_mf);
    exportGlobal('__vrml_node', __vrml_node);
    exportGlobal('__vrml_node_forget', __vrml_node_forget);
})(this);
