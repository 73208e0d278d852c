#!/usr/bin/python3
"""fault_killer: a fault of issue 11 (docs/faults.md). Kills the ROS node ~node
(e.g. av1/trajectory_planner) when simulation time reaches ~at [s]: a node of its
own process with SIGKILL (no chance to clean up, as a crash); a nodelet of its
AV's process (launch/av.launch nodelets:=true, the default: /av1/stack) by
unloading it from that process (`nodelet unload`), which then ends itself
naming the node (src/nodes/av_stack_node.cpp). The run must then end with
kpi.json ok: false and a reason naming the node (every node of the stack is
required="true": roslaunch ends the run), nothing left hanging.
  sim.launch kill_node:=av1/trajectory_planner kill_at:=30"""
import os
import signal
import subprocess
import sys
import xmlrpc.client

import rosgraph
import rosnode
import rospy


def main():
    rospy.init_node('fault_killer')
    node = rospy.get_param('~node')
    at = float(rospy.get_param('~at'))
    if not node.startswith('/'):
        node = '/' + node
    rate = rospy.Rate(50)
    while not rospy.is_shutdown() and rospy.get_time() < at:
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            return 0
    if rospy.is_shutdown():
        return 0
    try:
        master = rosgraph.Master('/fault_killer')
        uri = rosnode.get_api_uri(master, node, skip_cache=True)
        stack = node.rsplit('/', 1)[0] + '/stack'
        if not uri and rosnode.get_api_uri(master, stack, skip_cache=True):
            rospy.logwarn('fault_killer: unloading nodelet %s from its AV process %s at t=%.2f s (fault injection)',
                          node, stack, rospy.get_time())
            p = subprocess.run(['rosrun', 'nodelet', 'nodelet', 'unload', node, stack],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30)
            if p.returncode != 0:
                raise RuntimeError('nodelet unload failed: %s' % p.stdout.decode(errors='replace').strip())
            rospy.spin()
            return 0
        if not uri:
            raise RuntimeError('not registered')
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/fault_killer')
        if code != 1:
            raise RuntimeError('getPid failed')
        rospy.logwarn('fault_killer: killing %s (pid %d) with SIGKILL at t=%.2f s (fault injection)',
                      node, pid, rospy.get_time())
        os.kill(pid, signal.SIGKILL)
    except Exception as e:  # noqa: BLE001 (the master, XML-RPC and the kill raise several kinds)
        rospy.logerr('fault_killer: could not kill %s: %s', node, e)
        return 1
    rospy.spin()
    return 0


if __name__ == '__main__':
    sys.exit(main())
