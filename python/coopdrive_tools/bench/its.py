"""coopdrive bench its: encode and decode time of the stack's ETSI ITS UPER codec
(its_bench, Google Benchmark) beside pycrate's (the independent reference of the interop
tests), on the very same frames, in one script.

For each type (CAM, SPATEM, MAPEM), `--messages` random messages (its_codec random, our
random values inside every constraint; regional extensions left out) are written to one
frames file. Per round, alternating which side goes first:
- ours: its_bench times one pass over all frames of a type per iteration,
  `--benchmark_repetitions`; the time per message is a repetition's mean;
- pycrate: from_uper + get_val per frame (decode) and set_val + to_uper (encode), each
  message timed on its own.
Reported per type and direction: median and p99 of the time per message [us] for both,
and their ratio (ours / pycrate, the median of the per-round ratios). Written to
<out>/its_bench.json and printed.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time

from coopdrive_tools import cpp, path

TYPES = ('cam', 'spatem', 'mapem')


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def pycrate_times(kind, frames, reps):
    from pycrate_asn1dir import ITS, ITS_CAM_2  # the CAM of protocolVersion 2 (ITS-Container v2)
    t = {'cam': ITS_CAM_2.CAM_PDU_Descriptions.CAM, 'spatem': ITS.SPATEM_PDU_Descriptions.SPATEM,
         'mapem': ITS.MAPEM_PDU_Descriptions.MAPEM}[kind]
    dec, enc = [], []
    for _ in range(reps):
        for f in frames:
            t0 = time.perf_counter()
            t.from_uper(f)
            v = t.get_val()
            t1 = time.perf_counter()
            t.set_val(v)
            out = t.to_uper()
            t2 = time.perf_counter()
            assert out == f, 'pycrate re-encoded a frame differently'
            dec.append((t1 - t0) * 1e6)
            enc.append((t2 - t1) * 1e6)
    return dec, enc


def ours_times(binary, frames_file, reps):
    p = subprocess.run([binary, '--frames', frames_file, '--benchmark_repetitions=%d' % reps,
                        '--benchmark_format=json', '--benchmark_min_time=0.05'], capture_output=True, text=True, check=True)
    out = {}
    for b in json.loads(p.stdout)['benchmarks']:
        if b.get('run_type') != 'iteration':
            continue
        direction, kind = b['run_name'].split('/')
        per_msg_us = b['real_time'] * {'ns': 1e-3, 'us': 1.0, 'ms': 1e3}[b['time_unit']] / b['messages']
        out.setdefault((kind, direction), []).append(per_msg_us)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(prog='coopdrive bench its', description=__doc__.split('\n\n')[0])
    ap.add_argument('--messages', type=int, default=200, help='random messages per type (default 200)')
    ap.add_argument('--rounds', type=int, default=3, help='rounds, the side going first alternating (default 3)')
    ap.add_argument('--reps', type=int, default=10, help="its_bench repetitions per round (default 10)")
    ap.add_argument('--out', default=path('out', 'bench'), help='where its_bench.json goes (default out/bench)')
    a = ap.parse_args(argv)
    codec, bench = cpp.find('its_codec'), cpp.find('its_bench')
    os.makedirs(a.out, exist_ok=True)
    frames_file = os.path.join(a.out, 'its_frames.txt')
    frames = {}
    with open(frames_file, 'w') as f:
        for k in TYPES:
            lines = subprocess.run([codec, 'random', k, '--seed', '1', '--count', str(a.messages)], capture_output=True,
                                   text=True, check=True).stdout.splitlines()
            frames[k] = [bytes.fromhex(l.split('\t')[0]) for l in lines]
            for l in lines:
                f.write('%s\t%s\n' % (k, l.split('\t')[0]))
    ours, theirs, ratios = {}, {}, {}
    for r in range(a.rounds):
        sides = ['ours', 'pycrate'] if r % 2 == 0 else ['pycrate', 'ours']
        got = {}
        for side in sides:
            if side == 'ours':
                got['ours'] = ours_times(bench, frames_file, a.reps)
            else:
                got['pycrate'] = {}
                for k in TYPES:
                    d, e = pycrate_times(k, frames[k], 1)
                    got['pycrate'][(k, 'decode')], got['pycrate'][(k, 'encode')] = d, e
        for key, xs in got['ours'].items():
            ours.setdefault(key, []).extend(xs)
            theirs.setdefault(key, []).extend(got['pycrate'][key])
            ratios.setdefault(key, []).append(statistics.median(xs) / statistics.median(got['pycrate'][key]))
    rows = []
    for k in TYPES:
        for d in ('decode', 'encode'):
            key = (k, d)
            sizes = [len(f) for f in frames[k]]
            rows.append({'type': k, 'direction': d, 'messages': len(frames[k]),
                         'octets_median': statistics.median(sizes), 'octets_max': max(sizes),
                         'ours_median_us': statistics.median(ours[key]), 'ours_p99_us': pct(ours[key], 0.99),
                         'pycrate_median_us': statistics.median(theirs[key]), 'pycrate_p99_us': pct(theirs[key], 0.99),
                         'ratio': statistics.median(ratios[key]), 'ratio_min': min(ratios[key]),
                         'ratio_max': max(ratios[key])})
    cpu = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')), platform.processor())
    with open(os.path.join(a.out, 'its_bench.json'), 'w') as f:
        json.dump({'cpu': cpu, 'rows': rows, 'rounds': a.rounds, 'reps': a.reps}, f, indent=1)
    print('ETSI ITS UPER codec vs pycrate, per message [us] (%s; ours: its_bench, mean of a pass per repetition; '
          'pycrate: each message timed)' % cpu)
    print('%-7s %-7s %6s %7s  %10s %10s  %10s %10s  %8s' % ('type', 'dir', 'msgs', 'octets', 'ours med', 'ours p99',
                                                          'pyc med', 'pyc p99', 'ratio'))
    for r in rows:
        print('%-7s %-7s %6d %7.0f  %10.2f %10.2f  %10.1f %10.1f  %8.4f' % (
            r['type'], r['direction'], r['messages'], r['octets_median'], r['ours_median_us'], r['ours_p99_us'],
            r['pycrate_median_us'], r['pycrate_p99_us'], r['ratio']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
