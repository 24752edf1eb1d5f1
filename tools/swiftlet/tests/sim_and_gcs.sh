# Sourced by the ground-station end-to-end tests: starts `swiftlet sim` (drone with camera)
# and `swiftlet gcs` on free-ish loopback ports with a fresh key in $dir; sets $url, $sim, $gcs.
# usage: start_sim_and_gcs SWIFTLET DIR SECONDS [SIM OPTION...]
start_sim_and_gcs() {
  _bin=$1; _dir=$2; _seconds=$3
  shift 3
  _port=$(( 20000 + $$ % 20000 ))
  _vport=$(( _port + 1 )); _hport=$(( _port + 2 ))
  "$_bin" sim --address "127.0.0.1:$_port" --key "$_dir/key" --video-to "127.0.0.1:$_vport" \
    --duration $(( _seconds + 2 )) "$@" > /dev/null 2> "$_dir/sim.err" &
  sim=$!
  for _i in 1 2 3 4 5 6 7 8 9 10; do [ -f "$_dir/key" ] && break; sleep 0.2; done
  "$_bin" gcs --drone "127.0.0.1:$_port" --video "127.0.0.1:$_vport" --http "127.0.0.1:$_hport" \
    --key "$_dir/key" --seconds "$_seconds" 2> "$_dir/gcs.err" &
  gcs=$!
  url="http://127.0.0.1:$_hport"
}
