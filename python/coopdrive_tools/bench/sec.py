"""coopdrive bench sec: signing and verifying one V2X message (ETSI TS 103 097, docs/security.md)
beside OpenSSL's bare ECDSA P-256, per message, in one process (sec_bench).

- ours: the Signer (COER, SHA-256, ECDSA, by digest and with the ticket) and the Verifier
  (COER decode, the checks, the replay window, ECDSA; the ticket's chain cached as in a run);
- the floor: OpenSSL's EVP_PKEY_sign / EVP_PKEY_verify of the same digests, the key loaded once;
- interleaved message by message, the side going first alternating; --rounds processes, the
  figures of each round printed and the ratio's spread over the rounds.

Written: <out>/sec_bench.json (every round) and printed. The CPU of v2x_interface with signing
on and off at 20 AVs is `coopdrive bench fleet` (with launch arg security:=false for off)."""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys

from coopdrive_tools import cpp, path


def main(argv=None):
    ap = argparse.ArgumentParser(prog='coopdrive bench sec', description=__doc__.split('\n\n')[0])
    ap.add_argument('--messages', type=int, default=4000, help='messages per round (default 4000)')
    ap.add_argument('--rounds', type=int, default=3, help='rounds, each its own process (default 3)')
    ap.add_argument('--out', default=path('out', 'bench'), help='where sec_bench.json goes (default out/bench)')
    a = ap.parse_args(argv)
    bench = cpp.find('sec_bench')
    os.makedirs(a.out, exist_ok=True)
    rounds = []
    for r in range(a.rounds):
        f = os.path.join(a.out, 'sec_bench_round%d.json' % r)
        p = subprocess.run([bench, '--messages', str(a.messages), '--json', f], capture_output=True, text=True)
        if p.returncode != 0:
            print('coopdrive bench sec: sec_bench failed:\n' + p.stdout + p.stderr, file=sys.stderr)
            return 1
        with open(f) as fh:
            rounds.append(json.load(fh))
        os.remove(f)
    cpu = next((l.split(':', 1)[1].strip() for l in open('/proc/cpuinfo') if l.startswith('model name')),
               platform.processor())
    rows = []
    for ours, bare in (('sign', 'bare_sign'), ('sign_with_ticket', 'bare_sign'), ('verify', 'bare_verify'),
                       ('verify_with_ticket', 'bare_verify')):
        ratios = [x[ours]['median_us'] / x[bare]['median_us'] for x in rounds]
        rows.append({'what': ours, 'median_us': statistics.median(x[ours]['median_us'] for x in rounds),
                     'p99_us': statistics.median(x[ours]['p99_us'] for x in rounds),
                     'bare_median_us': statistics.median(x[bare]['median_us'] for x in rounds),
                     'bare_p99_us': statistics.median(x[bare]['p99_us'] for x in rounds),
                     'ratio': statistics.median(ratios), 'ratio_min': min(ratios), 'ratio_max': max(ratios)})
    out = {'cpu': cpu, 'nproc': os.cpu_count(), 'messages': a.messages, 'rounds': rounds, 'rows': rows,
           'verifications_per_second': statistics.median(x['verifications_per_second'] for x in rounds),
           'cam_octets': rounds[0]['cam_octets'], 'spatem_octets': rounds[0]['spatem_octets']}
    with open(os.path.join(a.out, 'sec_bench.json'), 'w') as f:
        json.dump(out, f, indent=1)
    print('Signed V2X messages per message [us] (%s, %d rounds x %d messages; medians over the rounds)'
          % (cpu, a.rounds, a.messages))
    print('%-20s %9s %9s  %9s %9s  %7s %13s' % ('', 'ours med', 'ours p99', 'bare med', 'bare p99', 'ratio',
                                               '(min..max)'))
    for r in rows:
        print('%-20s %9.1f %9.1f  %9.1f %9.1f  %7.2f  (%.2f..%.2f)' % (
            r['what'], r['median_us'], r['p99_us'], r['bare_median_us'], r['bare_p99_us'], r['ratio'], r['ratio_min'],
            r['ratio_max']))
    c, s = out['cam_octets'], out['spatem_octets']
    print('octets: CAM %d -> %d by digest, %d with the ticket; SPATEM %d -> %d by digest'
          % (c['plain'], c['by_digest'], c['with_ticket'], s['plain'], s['by_digest']))
    print('verifications per second, one core: %.0f' % out['verifications_per_second'])
    return 0


if __name__ == '__main__':
    sys.exit(main())
