# Sourced by the player tests: play_env, the command prefix that runs the
# player ($play).
# The sanitizer build: Mesa's DRI driver is unloaded when the window goes
# (glfwTerminate closes the display), which hides its globals from
# LeakSanitizer (their blocks look leaked) and the names of its frames
# (no suppression can match): the player runs with the driver kept loaded.
play_env=()
if ldd "$play" | grep -q libasan; then
  dri=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
  [ -f "$dri" ] && play_env=(env "LD_PRELOAD=$(ldd "$play" | awk '/libasan/ { print $3 }') $dri")
fi
