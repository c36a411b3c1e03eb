# Sourced by the viewer's test scripts: one virtual X server for the whole script, on a display
# Xvfb picks itself (-displayfd), stopped when the script exits; `xrun CMD...` runs a command on
# it. xvfb-run, started once per command, sometimes failed in its own clean-up while tests ran
# side by side: it exited 5 ("problem while cleaning up temporary directory") in place of the
# command's status and left its Xvfb running (docs/toolchain.md).
# usage: . x_server.sh; start_x_server [WIDTHxHEIGHTxDEPTH]   (default 1280x720x24)
start_x_server() {
    x_display_file=$(mktemp)
    Xvfb -displayfd 3 -screen 0 "${1:-1280x720x24}" -nolisten tcp -noreset 3> "$x_display_file" 2> /dev/null &
    x_pid=$!
    trap 'kill $x_pid 2> /dev/null; rm -f "$x_display_file"' EXIT
    # The display number is written once the server accepts connections.
    x_waited=0
    while [ ! -s "$x_display_file" ]; do
        kill -0 $x_pid 2> /dev/null || { echo "FAIL: Xvfb did not start" >&2; exit 1; }
        x_waited=$((x_waited + 1))
        [ $x_waited -le 300 ] || { echo "FAIL: Xvfb named no display within 30 s" >&2; exit 1; }
        sleep 0.1
    done
    x_display=:$(cat "$x_display_file")
}
xrun() { DISPLAY=$x_display "$@"; }
