"""What the benchmark scripts share: the machine line of their results."""
import os
import platform


def machine():
    """CPU, cores, memory and platform, as one line."""
    cpu = platform.processor()
    mem = float("nan")
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
        with open("/proc/meminfo") as f:
            mem = int(f.readline().split()[1]) / 2 ** 20
    except OSError:
        pass
    return "%s, %d cores, %.0f GiB, %s" % (cpu, os.cpu_count(), mem, platform.platform())
