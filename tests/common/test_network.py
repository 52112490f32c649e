"""A network of the test's own: one network namespace per host, joined by a
bridge in a namespace of its own (veth pairs on 10.77.0.0/24; the machine's
own interfaces are not touched), and the DDS configuration that finds peers
across it (config/dds/network/). Needs root."""

import os
import subprocess


def sh(*args):
    r = subprocess.run(list(args), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: {r.stderr.strip()}")
    return r.stdout


def namespace(prefix, host):
    return f"{prefix}-{host}"


def teardown(prefix):
    names = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
    for name in names:
        if name.startswith(prefix + "-"):
            subprocess.run(["ip", "netns", "delete", name], capture_output=True)


def left_behind(prefix):
    names = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True).stdout.split()
    return [n for n in names if n.startswith(prefix + "-")]


def verdict_after(prefix, failures, work):
    """The test's verdict (script_test.verdict), failing too on any namespace left behind."""
    from script_test import verdict
    left = left_behind(prefix)
    if left:
        failures.append(f"namespaces left behind: {left}")
    return verdict(failures, f"logs in {work}")


def build(prefix, addresses):
    """addresses: {host: "10.77.0.N"}. Each host gets wp0 on the bridge and its
    loopback, and nothing else: no default route, no way out."""
    switch = namespace(prefix, "switch")
    sh("ip", "netns", "add", switch)
    sh("ip", "-n", switch, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0")
    sh("ip", "-n", switch, "link", "set", "br0", "up")
    for host, address in addresses.items():
        ns = namespace(prefix, host)
        sh("ip", "netns", "add", ns)
        sh("ip", "link", "add", "wp0", "netns", ns, "type", "veth", "peer", "name", f"to-{host}", "netns", switch)
        sh("ip", "-n", switch, "link", "set", f"to-{host}", "master", "br0", "up")
        sh("ip", "-n", ns, "addr", "add", address + "/24", "dev", "wp0")
        sh("ip", "-n", ns, "link", "set", "wp0", "up")
        sh("ip", "-n", ns, "link", "set", "lo", "up")
        sh("ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", "wp0")


def escapes(prefix, hosts):
    """What lets a host reach beyond the test network (a default route, an
    interface but lo and wp0), one line per host; [] if none."""
    found = []
    for host in hosts:
        ns = namespace(prefix, host)
        routes = subprocess.run(["ip", "-n", ns, "route"], capture_output=True, text=True).stdout
        links = subprocess.run(["ip", "-n", ns, "-o", "link"], capture_output=True, text=True).stdout
        if "default" in routes or len(links.strip().splitlines()) != 2:
            found.append(f"{host}'s namespace reaches beyond the test network: {routes} {links}")
    return found


def dds_environment(config):
    return dict(os.environ, FASTRTPS_DEFAULT_PROFILES_FILE=os.path.join(config, "dds/network/fastdds.xml"),
                CYCLONEDDS_URI="file://" + os.path.join(config, "dds/network/cyclonedds.xml"))


def in_host(prefix, host, argv):
    return ["ip", "netns", "exec", namespace(prefix, host)] + list(argv)
