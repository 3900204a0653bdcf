#!/usr/bin/env bash
# libvrml installed (issue 13): `cmake --install` into a temporary prefix
# puts the one public header, both libraries, the plugins, pkg-config and
# CMake packages, the programs and the man page in their places; the
# shared library exports only vrml_*; the examples build from the
# installed package (pkg-config, the static archive, find_package) and
# run, their events equal to `vrml trace`; the Python ctypes example
# runs; `cpack -G DEB` makes a package that declares its dependencies.
#   install_check.sh BUILD_DIR SOURCE_DIR
set -u
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
p=$tmp/prefix
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
cmake --install "$build" --prefix "$p" >"$tmp/install.log" 2>&1 || { bad "cmake --install:"; cat "$tmp/install.log"; exit 1; }
lib=$(cd "$p" && ls -d lib* | head -1)
for f in include/vrml/vrml.h "$lib/libvrml.so.0" "$lib/libvrml.so" "$lib/libvrml.a" "$lib/pkgconfig/vrml.pc" \
         "$lib/cmake/vrml/vrmlConfig.cmake" "$lib/cmake/vrml/vrmlConfigVersion.cmake" bin/vrml bin/vrml-snap \
         bin/vrml-play share/man/man1/vrml.1 "$lib/vrml/libvrml_movie_ffmpeg.so" "$lib/vrml/libvrml_sound_sndfile.so" \
         "$lib/vrml/libvrml_image_oiio.so" "$lib/vrml/libvrml_net_curl.so"; do
  [ -e "$p/$f" ] || bad "not installed: $f"
done
headers=$(cd "$p/include" && find . -type f)
[ "$headers" = "./vrml/vrml.h" ] && ok "the one header installed" || bad "headers installed: $headers"
others=$(nm -D --defined-only "$p/$lib/libvrml.so" | awk '{ print $3 }' | grep -v '^vrml_')
[ -z "$others" ] && ok "libvrml.so exports only vrml_*" || bad "libvrml.so exports: $others"
soname=$(readelf -d "$p/$lib/libvrml.so" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = libvrml.so.0 ] && ok "soname $soname" || bad "soname '$soname'"
for cmd in check print trace snap play; do
  grep -q "^\.B vrml $cmd" "$p/share/man/man1/vrml.1" || bad "the man page has no '$cmd'"
done
for flag in until step start timeline size viewpoint out at every fields aa audio record script-timeout \
            script-memory max-fetch net-timeout no-cache offline; do
  grep -q -- "\\\\-\\\\-$(echo "$flag" | sed 's/-/\\\\-/g')" "$p/share/man/man1/vrml.1" || bad "the man page has no --$flag"
done

world=$src/worlds/animated_lights.wrl
"$p/bin/vrml" trace "$world" --until 2 --step 0.1 >"$tmp/want.txt" 2>/dev/null || bad "the installed vrml trace"
export PKG_CONFIG_PATH=$p/$lib/pkgconfig
# pkg-config, the shared library
cc "$src/examples/events.c" -o "$tmp/events" $(pkg-config --cflags --libs vrml) -Wl,-rpath,"$p/$lib" 2>"$tmp/cc.log" ||
  { bad "events.c with pkg-config:"; cat "$tmp/cc.log"; }
"$tmp/events" "$world" 2 0.1 >"$tmp/got.txt" 2>/dev/null && cmp -s "$tmp/want.txt" "$tmp/got.txt" &&
  ok "events.c (pkg-config): its events are vrml trace's" || bad "events.c's events differ from vrml trace's"
ldd "$tmp/events" | grep -q "$p/$lib/libvrml.so.0" && ok "it runs on the installed libvrml.so.0" ||
  bad "events.c does not run on the installed library"
# the static archive
cc "$src/examples/events.c" -o "$tmp/events_static" $(pkg-config --cflags vrml) "$p/$lib/libvrml.a" \
  $(pkg-config --static --libs vrml | sed 's/-lvrml\b//') 2>"$tmp/cc.log" || { bad "events.c with libvrml.a:"; cat "$tmp/cc.log"; }
"$tmp/events_static" "$world" 2 0.1 >"$tmp/got.txt" 2>/dev/null && cmp -s "$tmp/want.txt" "$tmp/got.txt" &&
  ! ldd "$tmp/events_static" | grep -q libvrml && ok "events.c on libvrml.a alone" || bad "events.c on libvrml.a"
# pkg-config with libpng: frames
cc "$src/examples/render.c" -o "$tmp/render" $(pkg-config --cflags --libs vrml libpng) -Wl,-rpath,"$p/$lib" \
  2>"$tmp/cc.log" || { bad "render.c:"; cat "$tmp/cc.log"; }
LSAN_OPTIONS=detect_leaks=0 "$tmp/render" "$world" "$tmp/frame" 3 0.5 2>"$tmp/render.err" &&
  [ "$(head -c 4 "$tmp/frame0002.png" | od -An -c | tr -d ' ')" = "211PNG" ] &&
  ok "render.c wrote its frames" || { bad "render.c:"; cat "$tmp/render.err"; }
# CMake's find_package
cmake -S "$src/examples" -B "$tmp/examples" -DCMAKE_PREFIX_PATH="$p" >"$tmp/cmake.log" 2>&1 &&
  cmake --build "$tmp/examples" >>"$tmp/cmake.log" 2>&1 &&
  "$tmp/examples/vrml_events" "$world" 2 0.1 >"$tmp/got.txt" 2>/dev/null && cmp -s "$tmp/want.txt" "$tmp/got.txt" &&
  ok "find_package(vrml): vrml::vrml builds and runs" || { bad "find_package(vrml):"; tail -20 "$tmp/cmake.log"; }
# Python through ctypes
python3 "$src/examples/drive.py" "$world" "$p/$lib/libvrml.so.0" >"$tmp/py.txt" 2>&1 &&
  grep -q "events in the first second" "$tmp/py.txt" && grep -q "unknown node 'NoSuchNode'" "$tmp/py.txt" &&
  ok "drive.py (ctypes)" || { bad "drive.py:"; cat "$tmp/py.txt"; }
# the Debian package
if command -v dpkg-shlibdeps >/dev/null; then
  (cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" >"$tmp/cpack.log" 2>&1)
  deb=$(ls "$tmp"/*.deb 2>/dev/null | head -1)
  if [ -n "$deb" ]; then
    depends=$(dpkg-deb --field "$deb" Depends)
    case "$depends" in
      *libosmesa*libc6*|*libc6*libosmesa*|*libosmesa*) ok "cpack -G DEB: $(basename "$deb"), Depends: ${depends:0:120}..." ;;
      *) bad "the package's Depends lack OSMesa: $depends" ;;
    esac
    dpkg-deb --contents "$deb" >"$tmp/contents"
    grep -q "usr/include/vrml/vrml.h" "$tmp/contents" || bad "the package has no header"
  else
    bad "cpack made no package:"; tail -20 "$tmp/cpack.log"
  fi
else
  echo "skip cpack: no dpkg-shlibdeps (dpkg-dev)"
fi
echo "install_check: $fail failed"
(( fail == 0 ))
