"""The cost ratio of docs/COUPLING.md (the Jacobian coupling): compliant_sphere at M* = 226 on the
coarse discretisation, serial_explicit against serial_implicit with iqn_jacobian and IQN-ILS at
several tolerances, first-guess orders (coupling.extrapolation) and input interpolations.

  python3 scripts/jacobian_wall_time.py cpu ROUNDS THREADS   # alternating runs: CPU and wall time
  python3 scripts/jacobian_wall_time.py callgrind            # instructions executed (valgrind)
  python3 scripts/jacobian_wall_time.py plot                 # docs/img/jacobian_cost.png

`cpu`: ROUNDS rounds of every case, each run right after an explicit one (the machine is shared
and its speed drifts: the ratio of each pair, then the median), from the CPU time of each child and
wall_time_s of summary.json; THREADS: default, or a count for BUBBLE_COSIM_THREADS. `callgrind`: one run of each case under valgrind's callgrind, one
thread; the instruction count does not depend on the machine's load (on a virtual machine whose
CPU time varies by +-30 % from run to run it is the stable figure). Both write their figures to
out/jacobian_cost/{cpu_THREADS,callgrind}.json; `plot` draws them with the iterations per step of the sweep
studies/sphere_mstar_first_guess.toml (run it first). From the repository root after
`cargo build --release -p master`; runs write to /tmp/jac_wall_*."""
import csv, json, os, re, resource, subprocess, sys, statistics
os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
RESULTS = 'out/jacobian_cost'


def save(mode, rows):
    os.makedirs(RESULTS, exist_ok=True)
    with open(f'{RESULTS}/{mode}.json', 'w') as f:
        json.dump(rows, f, indent=1)
B = os.environ.get('BUBBLE_COSIM', 'target/release/bubble-cosim')
COMMON = ('run scenes/compliant_sphere.toml --in-process --no-plots --set bubble.panels=20 '
          '--set boundary.sphere_panels=30 --set structure.fe.meridional_elements=30 '
          '--set structure.fe.mass_ratio=226').split()
# name: (scheme, acceleration, tolerance, extrapolation, interpolation)
CASES = [
    ('explicit', ('serial_explicit', 'none', None, None, None)),
    ('ils_default', ('serial_implicit', 'iqn_ils', None, None, None)),
    ('jac_default', ('serial_implicit', 'iqn_jacobian', None, None, None)),
    ('jac_e2', ('serial_implicit', 'iqn_jacobian', None, 2, None)),
    ('jac_1e-4_e1', ('serial_implicit', 'iqn_jacobian', 1e-4, 1, None)),
    ('jac_1e-4_e2', ('serial_implicit', 'iqn_jacobian', 1e-4, 2, None)),
    ('ils_1e-4_e1', ('serial_implicit', 'iqn_ils', 1e-4, 1, None)),
    ('ils_1e-4_e2', ('serial_implicit', 'iqn_ils', 1e-4, 2, None)),
    ('jac_1e-4_e2_i1', ('serial_implicit', 'iqn_jacobian', 1e-4, 2, 1)),
]


def args(name, case):
    s, a, tol, e, i = case
    out = [B] + COMMON + ['--out', f'/tmp/jac_wall_{name}', '--set', f'coupling.scheme={s}',
                          '--set', f'coupling.acceleration={a}']
    for key, v in (('tolerance', tol), ('extrapolation', e), ('interpolation', i)):
        if v is not None:
            out += ['--set', f'coupling.{key}={v}']
    return out


def summary(name):
    d = json.load(open(f'/tmp/jac_wall_{name}/summary.json'))
    return d['mean_iterations_per_step'], d['collapse_height'], d['collapse_time'], d['steps'], d['wall_time_s']


def cpu(rounds, threads):
    """Each case right after an explicit run, ROUNDS times: the ratio of each pair (the machine's
    speed drifts by tens of per cent within minutes; a pair shares it), then the median."""
    env = dict(os.environ)
    if threads != 'default':
        env['BUBBLE_COSIM_THREADS'] = threads

    def timed(name, case):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(args(name, case), env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime, summary(name)[4]

    explicit = dict(CASES)['explicit']
    ratios = {n: [] for n, _ in CASES}; wall_ratios = {n: [] for n, _ in CASES}
    for _ in range(rounds):
        for name, case in CASES:
            if name == 'explicit':
                continue
            c0, w0 = timed('explicit', explicit)
            c1, w1 = timed(name, case)
            ratios[name].append(c1 / c0)
            wall_ratios[name].append(w1 / w0)
    med = statistics.median
    print(f'threads {threads}, {rounds} rounds of (explicit, case) pairs, load {os.getloadavg()}')
    rows = {}
    for name, _ in CASES:
        if name == 'explicit':
            continue
        it, zc, tc, st, _ = summary(name)
        rows[name] = dict(it=it, zc=zc, tc=tc, steps=st, cpu_ratio=med(ratios[name]),
                          wall_ratio=med(wall_ratios[name]), cpu_ratios=ratios[name])
        print(f'{name}: it/step {it:.4f} z_c {zc:.8f} t_c {tc:.7f} steps {st}; CPU / explicit median '
              f'{med(ratios[name]):.2f} (pairs {[round(x, 2) for x in ratios[name]]}); wall / explicit '
              f'{med(wall_ratios[name]):.2f}')
    save(f'cpu_{threads}', rows)


def callgrind():
    counts = {}
    for name, case in CASES:
        env = dict(os.environ, BUBBLE_COSIM_THREADS='1')
        r = subprocess.run(['valgrind', '--tool=callgrind', f'--callgrind-out-file=/tmp/jac_wall_{name}.cg']
                           + args(name, case), env=env, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True, check=True)
        counts[name] = int(re.search(r'refs:\s+([\d,]+)', r.stderr).group(1).replace(',', ''))
    rows = {}
    for name, _ in CASES:
        it, zc, tc, st, _ = summary(name)
        rows[name] = dict(it=it, zc=zc, tc=tc, steps=st, instructions=counts[name],
                          ratio=counts[name] / counts['explicit'])
        print(f'{name}: it/step {it:.4f} z_c {zc:.8f} t_c {tc:.7f} steps {st}; instructions '
              f'{counts[name] / 1e9:.3f}e9 ({counts[name] / counts["explicit"]:.3f}x)')
    save('callgrind', rows)


LABELS = {
    'ils_default': 'IQN-ILS, 1e-6, e0 (default)', 'jac_default': 'iqn_jacobian, 1e-6, e0',
    'jac_e2': 'iqn_jacobian, 1e-6, e2', 'jac_1e-4_e1': 'iqn_jacobian, 1e-4, e1',
    'jac_1e-4_e2': 'iqn_jacobian, 1e-4, e2', 'ils_1e-4_e1': 'IQN-ILS, 1e-4, e1',
    'ils_1e-4_e2': 'IQN-ILS, 1e-4, e2', 'jac_1e-4_e2_i1': 'iqn_jacobian, 1e-4, e2, interp. 1',
}


def plot():
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.6))
    with open('out/sphere_mstar_first_guess/sweep.csv') as f:
        rows = [{k: v.strip('"') for k, v in r.items()} for r in csv.DictReader(f)]
    for acc, ls in (('iqn_jacobian', '-'), ('iqn_ils', '--')):
        for e, mk in (('0', 'o'), ('1', 's'), ('2', '^')):
            for tol, col in (('0.000001', 'C0'), ('0.0001', 'C1')):
                pts = sorted((float(r['structure.fe.mass_ratio']), float(r['mean_iterations_per_step']))
                             for r in rows if r['coupling.acceleration'] == acc and r['coupling.extrapolation'] == e
                             and r['coupling.tolerance'] == tol and r['exit_code'] == '0')
                if pts:
                    a.semilogx(*zip(*pts), ls=ls, marker=mk, color=col, ms=4, lw=1,
                               label=f'{acc}, tol {float(tol):g}, extrapolation {e}')
    a.axhline(2.5, color='k', lw=0.6, ls=':')
    a.set_xlabel('M*'); a.set_ylabel('iterations per step (mean)')
    a.set_title('compliant_sphere, serial implicit: iterations per step')
    a.legend(fontsize=6.5, ncol=2)
    cg = json.load(open(f'{RESULTS}/callgrind.json'))
    load = lambda f: json.load(open(f'{RESULTS}/{f}.json')) if os.path.exists(f'{RESULTS}/{f}.json') else {}
    one, two = load('cpu_1'), load('cpu_default')
    names = [n for n, _ in CASES if n != 'explicit' and n in cg]
    y = range(len(names))
    b.barh([i + 0.27 for i in y], [cg[n]['ratio'] for n in names], height=0.27, label='instructions (callgrind)')
    if one:
        b.barh(list(y), [one[n]['cpu_ratio'] for n in names], height=0.27,
               label='CPU time, 1 thread (median of 5 pairs)')
    if two:
        b.barh([i - 0.27 for i in y], [two[n]['wall_ratio'] for n in names], height=0.27,
               label='wall time, 2 threads (median of 5 pairs)')
    b.axvline(1.5, color='k', lw=0.8, ls=':')
    b.set_yticks(list(y)); b.set_yticklabels([LABELS.get(n, n) for n in names], fontsize=7)
    b.set_xlabel('cost / serial_explicit (M* = 226)')
    b.set_title('cost against the explicit scheme (1.5x dotted)')
    b.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig('docs/img/jacobian_cost.png', dpi=110)


if __name__ == '__main__':
    mode = sys.argv[1] if len(sys.argv) > 1 else 'cpu'
    if mode == 'callgrind':
        callgrind()
    elif mode == 'plot':
        plot()
    else:
        cpu(int(sys.argv[2]) if len(sys.argv) > 2 else 5, sys.argv[3] if len(sys.argv) > 3 else '1')
