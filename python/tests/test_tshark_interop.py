"""The stack's GeoNetworking frames read by a decoder the project did not write: Wireshark's
dissectors (tshark, Debian) on pcaps of the RSU's frames (issue 20). its_pcap (src/apps)
writes the RSU's MAPEM / SPATEM frames for every signal of a net and prints what it sent (JER);
tshark must dissect every frame without an error and read the same signal groups, event
states, min / max / likely end times, advisory speeds and zone lengths (SPATEM), and lane ids,
connections and signal groups (MAPEM). The shipped recording of a Bologna session
(test/data/bologna_rsu.pcap) is read by tshark and by the stack alike."""
import json
import os
import shutil
import subprocess

import pytest

from coopdrive_tools import ROOT, cpp

TSHARK = shutil.which('tshark')


@pytest.fixture(autouse=True)
def _tshark():
    # Not skipped: scripts/install_deps.sh installs it, and an interop test that did not run
    # must not pass unseen.
    assert TSHARK is not None, 'tshark (Debian) is not installed: run scripts/install_deps.sh'

EVENT_STATES = ['unavailable', 'dark', 'stop-Then-Proceed', 'stop-And-Remain', 'pre-Movement',
                'permissive-Movement-Allowed', 'protected-Movement-Allowed', 'permissive-clearance',
                'protected-clearance', 'caution-Conflicting-Traffic']
ADVISORY_TYPES = ['none', 'greenwave', 'ecoDrive', 'transit']
SPATEM_FIELDS = ['dsrc.signalGroup', 'dsrc.eventState', 'dsrc.minEndTime', 'dsrc.maxEndTime', 'dsrc.likelyTime',
                 'dsrc.type', 'dsrc.speed', 'dsrc.distance', 'dsrc.moy', 'dsrc.timeStamp']
MAPEM_FIELDS = ['dsrc.laneID', 'dsrc.lane', 'dsrc.signalGroup', 'dsrc.ingressApproach', 'dsrc.egressApproach']


def its_pcap(*args):
    p = subprocess.run([cpp.find('its_pcap')] + list(args), capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def tshark_fields(pcap, fields):
    """{frame number: {field: [values in order]}} as tshark dissects the file."""
    cmd = [TSHARK, '-r', pcap, '-T', 'fields', '-E', 'occurrence=a', '-E', 'aggregator=|', '-e', 'frame.number',
           '-e', 'btpb.dstport', '-e', '_ws.expert'] + sum((['-e', f] for f in fields), [])
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    out = {}
    for line in p.stdout.splitlines():
        cols = line.split('\t')
        n = int(cols[0])
        out[n] = {'port': cols[1], 'expert': cols[2]}
        for f, v in zip(fields, cols[3:]):
            out[n][f] = [int(x) for x in v.split('|')] if v else []
    return out


def sent_spatem(m):
    """What the SPATEM said, in tshark's field order (depth first, in the message's order)."""
    f = {k: [] for k in SPATEM_FIELDS}
    for ist in m['spat']['intersections']:
        for k, jk in (('dsrc.moy', 'moy'), ('dsrc.timeStamp', 'timeStamp')):
            if jk in ist:
                f[k].append(ist[jk])
        for st in ist['states']:
            f['dsrc.signalGroup'].append(st['signalGroup'])
            for ev in st['state-time-speed']:
                f['dsrc.eventState'].append(EVENT_STATES.index(ev['eventState']))
                for k in ('minEndTime', 'maxEndTime', 'likelyTime'):
                    if k in ev.get('timing', {}):
                        f['dsrc.' + k].append(ev['timing'][k])
                for a in ev.get('speeds', []):
                    f['dsrc.type'].append(ADVISORY_TYPES.index(a['type']))
                    if 'speed' in a:
                        f['dsrc.speed'].append(a['speed'])
                    if 'distance' in a:
                        f['dsrc.distance'].append(a['distance'])
    return f


def sent_mapem(m):
    f = {k: [] for k in MAPEM_FIELDS}
    for g in m['map']['intersections']:
        for lane in g['laneSet']:
            f['dsrc.laneID'].append(lane['laneID'])
            for k in ('ingressApproach', 'egressApproach'):
                if k in lane:
                    f['dsrc.' + k].append(lane[k])
            for c in lane.get('connectsTo', []):
                f['dsrc.lane'].append(c['connectingLane']['lane'])
                if 'signalGroup' in c:
                    f['dsrc.signalGroup'].append(c['signalGroup'])
    return f


@pytest.mark.parametrize('net,seconds', [('test/data/grid3x3.net.xml', 40),
                                         ('maps/bologna_acosta/acosta_buslanes.net.xml', 20)])
def test_tshark_reads_what_the_rsu_sent(tmp_path, net, seconds):
    pcap = str(tmp_path / 'rsu.pcap')
    sent = {}
    for line in its_pcap('rsu', os.path.join(ROOT, net), pcap, '--seconds', str(seconds), '--aglosa').splitlines():
        n, port, jer = line.split('\t', 2)
        sent[int(n)] = (int(port), json.loads(jer))
    spatems = {n for n, (p, _) in sent.items() if p == 2004}
    mapems = {n for n, (p, _) in sent.items() if p == 2003}
    assert len(spatems) >= 10 * seconds and len(mapems) >= seconds
    assert any(sent_spatem(sent[n][1])['dsrc.speed'] for n in spatems), 'no advisory speed was sent'
    got_s = tshark_fields(pcap, SPATEM_FIELDS)
    got_m = tshark_fields(pcap, MAPEM_FIELDS)
    assert set(got_s) == set(sent), 'tshark read %d frames of %d' % (len(got_s), len(sent))
    for n in spatems:
        assert got_s[n]['port'] == '2004' and got_s[n]['expert'] == '', (n, got_s[n])
        want = sent_spatem(sent[n][1])
        for k in SPATEM_FIELDS:
            assert got_s[n][k] == want[k], 'frame %d %s: tshark %s, sent %s' % (n, k, got_s[n][k], want[k])
    for n in mapems:
        assert got_m[n]['port'] == '2003' and got_m[n]['expert'] == '', (n, got_m[n])
        want = sent_mapem(sent[n][1])
        for k in MAPEM_FIELDS:
            assert got_m[n][k] == want[k], 'frame %d %s: tshark %s, sent %s' % (n, k, got_m[n][k], want[k])


def test_the_shipped_bologna_recording_reads_alike_in_tshark_and_the_stack():
    pcap = os.path.join(ROOT, 'test', 'data', 'bologna_rsu.pcap')
    ours = {}
    for line in its_pcap('read', pcap).splitlines():
        n, t, port, jer = line.split('\t', 3)
        assert not jer.startswith('error'), line
        ours[int(n)] = (int(port), json.loads(jer))
    got = tshark_fields(pcap, SPATEM_FIELDS)
    assert set(got) == set(ours) and len(ours) > 1000
    for n, (port, m) in ours.items():
        assert got[n]['expert'] == '', (n, got[n])
        if port == 2004:
            want = sent_spatem(m)
            for k in SPATEM_FIELDS:
                assert got[n][k] == want[k], 'frame %d %s: tshark %s, the stack %s' % (n, k, got[n][k], want[k])


CAM_FIELDS = ['its.stationID', 'cam.generationDeltaTime', 'its.latitude', 'its.longitude', 'its.headingValue',
              'its.speedValue', 'its.vehicleLengthValue', 'cam.vehicleWidth', 'its.longitudinalAccelerationValue',
              'its.ExteriorLights.leftTurnSignalOn', 'its.ExteriorLights.rightTurnSignalOn']


def sent_cam(m):
    """What the CAM said, in tshark's fields (the ITS PDU header's stationID first)."""
    p = m['cam']['camParameters']
    pos = p['basicContainer']['referencePosition']
    hf = p['highFrequencyContainer']['basicVehicleContainerHighFrequency']
    lights = int(p['lowFrequencyContainer']['basicVehicleContainerLowFrequency']['exteriorLights'], 16)
    return {'its.stationID': [m['header']['stationID']], 'cam.generationDeltaTime': [m['cam']['generationDeltaTime']],
            'its.latitude': [pos['latitude']], 'its.longitude': [pos['longitude']],
            'its.headingValue': [hf['heading']['headingValue']], 'its.speedValue': [hf['speed']['speedValue']],
            'its.vehicleLengthValue': [hf['vehicleLength']['vehicleLengthValue']],
            'cam.vehicleWidth': [hf['vehicleWidth']],
            'its.longitudinalAccelerationValue': [hf['longitudinalAcceleration']['longitudinalAccelerationValue']],
            # BIT STRING bit 0 is the octet's most significant: leftTurnSignalOn is bit 2, right bit 3
            'its.ExteriorLights.leftTurnSignalOn': [(lights >> 5) & 1],
            'its.ExteriorLights.rightTurnSignalOn': [(lights >> 4) & 1]}


@pytest.mark.parametrize('net', ['test/data/grid3x3.net.xml', 'maps/bologna_acosta/acosta_buslanes.net.xml'])
def test_tshark_reads_the_cams_the_avs_sent(tmp_path, net):
    """The AVs' frames (world::AvSender): tshark dissects every CAM without expert info and reads
    the position, speed, heading, size, acceleration and turn signal that were sent; MAVEN's
    awareness and platoon messages are BTP-B packets on ports 2191 / 2192 that it does not
    claim, also without expert info."""
    pcap = str(tmp_path / 'avs.pcap')
    sent = {}
    for line in its_pcap('avs', os.path.join(ROOT, net), pcap, '--seconds', '12', '--avs', '4').splitlines():
        n, port, jer = line.split('\t', 2)
        sent[int(n)] = (int(port), json.loads(jer))
    cams = {n for n, (p, _) in sent.items() if p == 2001}
    assert len(cams) == 4 * 120
    assert {p for p, _ in sent.values()} == {2001, 2191, 2192}
    lights = [sent_cam(sent[n][1]) for n in cams]
    assert any(s['its.ExteriorLights.leftTurnSignalOn'] == [1] for s in lights), 'no left turn signal was sent'
    assert any(s['its.ExteriorLights.rightTurnSignalOn'] == [1] for s in lights), 'no right turn signal was sent'
    got = tshark_fields(pcap, CAM_FIELDS)
    assert set(got) == set(sent), 'tshark read %d frames of %d' % (len(got), len(sent))
    for n, (port, m) in sent.items():
        assert got[n]['port'] == str(port) and got[n]['expert'] == '', (n, got[n])
        if port == 2001:
            want = sent_cam(m)
            for k in CAM_FIELDS:
                assert got[n][k] == want[k], 'frame %d %s: tshark %s, sent %s' % (n, k, got[n][k], want[k])


def test_tshark_reads_the_header_and_signer_of_signed_frames(tmp_path):
    """GN secured packets (issue 22, TS 103 097): its_pcap rsu --pki signs every RSU frame as a
    run does (sec::signFrame) with the RSU's ticket of a PKI made for the recording. tshark dissects the secured packets without expert
    info (but its note that a single-hop broadcast has a remaining hop limit of 1) and reads the
    psid (137 SPATEM, 138 MAPEM), the generation time and the signer (the ticket's HashedId8 as
    digest, or the certificate, by name, once a second) that were sent, and still the SPATEM
    inside."""
    pcap = str(tmp_path / 'signed.pcap')
    sent = {}
    for line in its_pcap('rsu', os.path.join(ROOT, 'test/data/grid3x3.net.xml'), pcap, '--seconds', '5',
                         '--pki', str(tmp_path / 'pki')).splitlines():
        n, port, jer, header = line.split('\t', 3)
        sent[int(n)] = (int(port), json.loads(jer), json.loads(header))
    assert {h['signer'] for _, _, h in sent.values()} == {'digest', 'certificate'}
    cmd = [TSHARK, '-r', pcap, '-T', 'fields', '-E', 'occurrence=a', '-E', 'aggregator=|', '-e', 'frame.number',
           '-e', '_ws.expert', '-e', 'ieee1609dot2.psid', '-e', 'ieee1609dot2.generationTime',
           '-e', 'ieee1609dot2.digest', '-e', 'ieee1609dot2.name', '-e', 'dsrc.signalGroup',
           '-e', 'btpb.dstport', '-e', 'ieee1609dot2.signer']
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    got = {}
    for line in p.stdout.splitlines():
        c = line.split('\t')
        got[int(c[0])] = c
    assert set(got) == set(sent)
    for n, (port, m, h) in sent.items():
        c = got[n]
        expert = [e for e in c[1].split('|') if e and 'Remain Hop Limit' not in e]
        assert expert == [], (n, c)
        assert c[2].split('|')[0] == str(h['psid']), (n, c)
        assert c[3].split('|')[0] == str(h['generationTime']), (n, c)
        assert c[7] == str(port), (n, c)
        if h['signer'] == 'digest':
            assert c[8] == '0' and c[4].replace(':', '') == h['digest'], (n, c)
        else:
            assert c[8] == '1' and c[5] == 'rsu', (n, c)
        if port == 2004:
            assert c[6] != '', 'tshark did not reach the SPATEM inside the secured packet'


def test_tshark_reads_the_signed_cams_of_the_avs_with_their_generation_location(tmp_path):
    """The AVs' signed frames (its_pcap avs --pki: world::AvSender's frames signed as
    v2x_interface signs them): tshark reads psid 36 and the generation location (the GN source
    position) in each CAM's header, 10173 (MAVEN's) for the awareness and platoon messages, the
    generation time, and each AV's ticket by name or by its digest; no expert info. Wireshark
    hands a signed payload on by its ITS-AID: it reaches the CAM inside (36), not MAVEN's
    messages (10173, the stack's own number, which it does not know)."""
    pcap = str(tmp_path / 'avs.pcap')
    sent = {}
    for line in its_pcap('avs', os.path.join(ROOT, 'test/data/grid3x3.net.xml'), pcap, '--seconds', '3', '--avs', '3',
                         '--pki', str(tmp_path / 'pki')).splitlines():
        n, port, jer, header = line.split('\t', 3)
        sent[int(n)] = (int(port), json.loads(jer), json.loads(header))
    cmd = [TSHARK, '-r', pcap, '-T', 'fields', '-E', 'occurrence=a', '-E', 'aggregator=|', '-e', 'frame.number',
           '-e', '_ws.expert', '-e', 'ieee1609dot2.psid', '-e', 'ieee1609dot2.generationTime',
           '-e', 'ieee1609dot2.latitude', '-e', 'ieee1609dot2.longitude', '-e', 'btpb.dstport',
           '-e', 'ieee1609dot2.signer', '-e', 'ieee1609dot2.digest', '-e', 'ieee1609dot2.name', '-e', 'its.stationID']
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    got = {int(l.split('\t')[0]): l.split('\t') for l in p.stdout.splitlines()}
    assert set(got) == set(sent)
    cams = names = 0
    for n, (port, m, h) in sent.items():
        c = got[n]
        expert = [e for e in c[1].split('|') if e and 'Remain Hop Limit' not in e]
        assert expert == [], (n, c)
        assert c[2].split('|')[0] == str(h['psid']) == ('36' if port == 2001 else '10173'), (n, c, h)
        assert c[3].split('|')[0] == str(h['generationTime']), (n, c)
        assert c[6] == (str(port) if port == 2001 else ''), (n, c)
        if port == 2001:
            cams += 1
            assert (int(c[4].split('|')[0]), int(c[5].split('|')[0])) == (h['latitude'], h['longitude']), (n, c, h)
            assert str(m['header']['stationID']) in c[10].split('|'), 'tshark did not reach the CAM inside'
        else:
            assert 'latitude' not in h and c[4] == '', (n, c, h)
        if h['signer'] == 'digest':
            assert c[7] == '0' and c[8].replace(':', '') == h['digest'], (n, c)
        else:
            names += 1
            assert c[7] == '1' and c[9] in ('av1', 'av2', 'av3'), (n, c)
    assert cams == 3 * 30 and names == 3 * 3, (cams, names)
