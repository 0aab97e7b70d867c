#!/bin/bash
# make test-slurm: a private one-node Slurm cluster in a temporary folder
# (munged and slurmd/slurmctld started as root, on free ports), the job
# array and dependent merge of docs/sweeps.md run with sbatch --wait on a
# small sweep, the merged CSV compared with the unsharded one; every
# daemon this started is stopped by its pid.
#   bash tests/slurm/run.sh ./pnsim
set -u
PNSIM=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
docs="$here/../../docs/sweeps.md"
[ "$(id -u)" = 0 ] || { echo "test-slurm: needs root (it starts munged and the Slurm daemons)"; exit 1; }
for t in munged slurmctld slurmd sbatch sinfo; do
    command -v $t >/dev/null || { echo "test-slurm: $t missing (make deps-slurm)"; exit 1; }
done
tmp=$(mktemp -d /tmp/pnsim-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
stop() {
    for f in "$tmp"/slurmd.pid "$tmp"/slurmctld.pid "$tmp"/munged.pid; do
        [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null
    done
    sleep 1
    for f in "$tmp"/slurmd.pid "$tmp"/slurmctld.pid "$tmp"/munged.pid; do
        [ -s "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
    done
    rm -rf "$tmp"
}
trap stop EXIT
fail() { echo "FAIL test-slurm: $*"; for l in "$tmp"/*.log; do echo "== $l"; tail -5 "$l"; done; exit 1; }

# munge: Debian's package made the key; our own daemon and socket
munged --force --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" \
    --seed-file="$tmp/munge.seed" 2>/dev/null || fail "munged did not start"

# free ports for this cluster alone
# a random port nothing listens on (a connection to it is refused)
port() {
    local p
    while :; do
        p=$(shuf -i 20000-60000 -n 1)
        (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
    done
}
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=pnsimtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(port)
SlurmdPort=$(port)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 60); do
    sinfo -h -o '%t' 2>/dev/null | grep -q '^idle' && break
    sleep 0.5
done
sinfo -h -o '%t' | grep -q '^idle' || fail "the node did not come up"

# the scripts exactly as docs/sweeps.md gives them
cd "$tmp/work"
extract() { awk -v f="$1" '$0 == "<!-- " f " -->" { on = 1; next } on && /^```/ { if (started) exit; started = 1; next } on && started' "$docs"; }
extract sweep.sbatch > sweep.sbatch
extract merge.sbatch > merge.sbatch
extract submit > submit.sh
[ -s sweep.sbatch ] && [ -s merge.sbatch ] && [ -s submit.sh ] || fail "docs/sweeps.md has no Slurm scripts"
ARGS="--scene teapot --size 48x48 --set machine.region=16 --grid normal.bits=8..30:2 --grid shade.frac=11,14 --set renorm.frac=auto --set machine.pe_memory_bits=auto"
export PNSIM ARGS
N=3 timeout 600 bash submit.sh || fail "the array and merge jobs failed"
[ -s sweep.csv ] || fail "no merged sweep.csv"
"$PNSIM" sweep $ARGS -o whole.csv --quiet >/dev/null || fail "the unsharded sweep failed"
cmp -s whole.csv sweep.csv || fail "the merged Slurm sweep differs from the unsharded one"
cmp -s whole.csv.json sweep.csv.json || fail "the merged sidecar differs from the unsharded one"
echo "test-slurm: 3 array tasks + dependent merge on a private cluster: $(($(wc -l < sweep.csv) - 1)) rows, identical to the unsharded sweep"
