"""heli_graph.host: isolation of runs on one host: a ROS_DOMAIN_ID claimed per run or test, and the
removal of Fast DDS shared-memory ports a killed process left half made. No rclpy.
"""

DOMAIN_LOCK_DIR = '/tmp/heli_feso_smc_domains'


def claim_domain_id():
    """Take a ROS_DOMAIN_ID in 1..101 that no other run or test on this machine holds.

    The claim is an exclusive flock on ``/tmp/heli_feso_smc_domains/<id>.lock``, held by the
    returned open file until it is closed or the process ends (the kernel drops it then, so a
    crashed run never blocks the next). The tests and the demo use it so that graphs running at
    the same time on one machine never see each other.

    Returns
    -------
    (int, file)
        The domain id and the lock file.
    """
    import fcntl
    import os
    import random
    import time

    os.makedirs(DOMAIN_LOCK_DIR, exist_ok=True)
    ids = list(range(1, 102))
    random.Random(os.getpid() ^ time.monotonic_ns()).shuffle(ids)
    for domain in ids:
        fh = open(os.path.join(DOMAIN_LOCK_DIR, f'{domain}.lock'), 'w')
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.close()
            continue
        return domain, fh
    raise RuntimeError(f'no free ROS_DOMAIN_ID in 1..101 (all locked under {DOMAIN_LOCK_DIR}); '
                       'set ROS_DOMAIN_ID yourself')


SHM_DIR = '/dev/shm'
"""Where Fast DDS keeps its shared-memory transport's segments (``fastrtps_port<N>`` per port)."""


def remove_abandoned_shm_ports(min_age_s=10.0, shm_dir=SHM_DIR):
    """Remove Fast DDS shared-memory ports whose creator died before it had initialised them.

    Fast DDS (the default RMW's DDS) creates one shared-memory segment per port,
    ``fastrtps_port<N>``, and sizes it right after creating it. A process killed between the two
    (a SIGKILL, an OOM kill) leaves an empty file behind, and from then on every participant that
    opens port ``N`` -- the first participant of one ROS domain -- waits forever inside
    ``rcl_node_init`` (boost.interprocess spins until the segment is initialised). Seen here: a
    recorder that never printed a line, on the same domain, until the machine was rebooted.

    Such a segment is an empty ``fastrtps_port<N>`` file older than ``min_age_s`` (a live creator
    sizes it within microseconds); it is removed with its lock file (``_el``) and its named mutex
    (``sem.fastrtps_port<N>_mutex``), and the next participant creates all three afresh. Ports in
    use are never empty and are left alone.

    Returns
    -------
    list of str
        The names of the files removed (empty on a healthy machine, or without ``shm_dir``).
    """
    import os
    import re
    import time

    removed = []
    try:
        names = os.listdir(shm_dir)
    except OSError:
        return removed
    now = time.time()
    for name in names:
        if not re.fullmatch(r'fastrtps_port\d+', name):
            continue
        path = os.path.join(shm_dir, name)
        try:
            st = os.stat(path)
        except OSError:
            continue
        if st.st_size != 0 or now - st.st_mtime < min_age_s:
            continue
        for victim in (name, f'{name}_el', f'sem.{name}_mutex'):
            try:
                os.unlink(os.path.join(shm_dir, victim))
                removed.append(victim)
            except OSError:
                pass
    return removed
