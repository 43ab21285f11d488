# The set-up both distributed checks share (sourced by mpi_test.sh and option_matrix.sh with
# their arguments BIN_DIR SOURCE_DIR): the tools, a scratch folder removed on exit, one
# thread per rank, and the mpirun line (root needs --allow-run-as-root).
bin=$1
src=$2
py=${PYTHON:-/usr/bin/python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
mpi=(mpirun --oversubscribe -x OMP_NUM_THREADS)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
