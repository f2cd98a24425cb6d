"""The wall-time ratio of docs/COUPLING.md (issue 19): compliant_sphere at M* = 226 on the coarse
discretisation, serial_explicit against serial_implicit with iqn_jacobian and IQN-ILS at interpolation 0
and 1, alternating runs (the machine is shared: ratios within one session); wall_time_s of
summary.json and the CPU time of each child. `python3 scripts/jacobian_wall_time.py ROUNDS THREADS`
(THREADS: default, or a count for BUBBLE_COSIM_THREADS), from the repository root after
`cargo build --release -p master`; runs write to /tmp/jac_wall_*."""
import json, os, resource, subprocess, sys, statistics, time
os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
B = 'target/release/bubble-cosim'
COMMON = ('run scenes/compliant_sphere.toml --in-process --no-plots --set bubble.panels=20 '
          '--set boundary.sphere_panels=30 --set structure.fe.meridional_elements=30 '
          '--set structure.fe.mass_ratio=226').split()
CASES = [('explicit', 'serial_explicit', 'none', 1), ('jac_i0', 'serial_implicit', 'iqn_jacobian', 0),
         ('jac_i1', 'serial_implicit', 'iqn_jacobian', 1), ('ils_i0', 'serial_implicit', 'iqn_ils', 0),
         ('ils_i1', 'serial_implicit', 'iqn_ils', 1)]
rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
threads = sys.argv[2] if len(sys.argv) > 2 else 'default'
wall = {c[0]: [] for c in CASES}; cpu = {c[0]: [] for c in CASES}; info = {}
for r in range(rounds):
    for name, s, a, i in CASES:
        env = dict(os.environ)
        if threads != 'default':
            env['BUBBLE_COSIM_THREADS'] = threads
        out = f'/tmp/jac_wall_{name}'
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([B] + COMMON + ['--out', out, '--set', f'coupling.scheme={s}', '--set',
                       f'coupling.acceleration={a}', '--set', f'coupling.interpolation={i}'],
                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        d = json.load(open(out + '/summary.json'))
        wall[name].append(d['wall_time_s'])
        cpu[name].append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        info[name] = (d['mean_iterations_per_step'], d['collapse_height'], d['collapse_time'], d['steps'])
med = lambda v: statistics.median(v)
e_w, e_c = med(wall['explicit']), med(cpu['explicit'])
print(f'threads {threads}, {rounds} alternating rounds, load {os.getloadavg()}')
for name, *_ in CASES:
    it, zc, tc, st = info[name]
    print(f'{name}: it/step {it:.4f} z_c {zc:.8f} t_c {tc:.7f} steps {st}; wall median {med(wall[name]):.3f} s '
          f'({med(wall[name]) / e_w:.2f}x) runs {[round(x, 2) for x in wall[name]]}; '
          f'cpu median {med(cpu[name]):.3f} s ({med(cpu[name]) / e_c:.2f}x) runs {[round(x, 2) for x in cpu[name]]}')
