"""Benchmark of the aircraft <-> ground link (issue 5 targets). ``make bench`` runs it.

    .venv/bin/python bench/bench_link.py [--frames 16] [--seconds 10] [--fuzz 100000] [--json out.json]

1. depth codecs on the same VGA frames: ratio, encode/decode ms, bit-exactness, vs PNG-16;
2. JPEG sizes and times by quality;
3. one full RGB-D frame encode + fragment (HMAC) + reassemble (verify, FEC bookkeeping) +
   decode, single thread: target median <= 8 ms;
4. 30 frames/s of one vehicle over loopback UDP (sender in its own process, as on the aircraft):
   target < 1 % of frames lost to CPU; then 1 % and 10 % random datagram loss (sender-side
   injection with reordering and duplication): targets >= 95 % complete and >= 99.9 %
   metadata at 1 %, >= 99 % metadata at 10 %;
5. 100 000 fuzzed datagrams into the receive path: no exception, counters add up, memory bounded.

Frames come from the simulator (``onboard.sim``, scenario flight5) when it imports, else from
``onboard.link.synthetic``; the output says which. Timings on a shared 2-core machine are
noisy: compare ratios, and re-run before drawing conclusions from small differences.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from gcs.ingest import ReceiverConfig, start_receiver  # noqa: E402
from gcs.ingest.fuzz import fuzz_receiver  # noqa: E402
from onboard.link import Keyring, LinkConfig, LinkSender, StreamSettings, load_key_file, parse_impair  # noqa: E402
from onboard.link.auth import generate_key, write_key_file  # noqa: E402
from onboard.link.bundle import BundleAssembler, frag_payload_size, fragment_bundle, parse_frag  # noqa: E402
from onboard.link.codecs import (  # noqa: E402
    DepthCodec,
    available_depth_codecs,
    best_depth_codec,
    decode_depth,
    decode_rgb,
    encode_depth,
    encode_rgb,
)
from onboard.link.fec import CODE_NAMES, FEC_RAPTORQ, FEC_RS, FEC_XOR2D, available_codes  # noqa: E402
from onboard.link.impair import Impairment  # noqa: E402
from onboard.link.protocol import MsgType, PacketWriter, parse_header, verify  # noqa: E402
from onboard.sources.base import Frame  # noqa: E402


def load_frames(n: int) -> tuple[list[Frame], str]:
    """``n`` VGA RGB-D frames: the simulator's if available, else synthetic ones."""
    try:
        from onboard.sim.source import SimSource

        src = SimSource("flight5", frames=n)
        frames = list(src)
        if frames and frames[0].depth.shape == (480, 640) and frames[0].rgb is not None:
            return frames, f"simulator flight5, {n} frames 640x480"
    except Exception as exc:  # noqa: BLE001 - any simulator problem: fall back, say so
        print(f"(simulator unavailable: {type(exc).__name__}: {exc}; using synthetic frames)")
    from onboard.link.synthetic import SyntheticFlight

    return list(SyntheticFlight(frames=n)), f"onboard.link.synthetic, {n} frames 640x480"


def ms(values: list[float]) -> float:
    return statistics.median(values) * 1000.0


# ----------------------------------------------------------------------------- 1, 2
def bench_codecs(frames: list[Frame]) -> dict[str, Any]:
    rows = {}
    raw = frames[0].depth.nbytes
    for codec in available_depth_codecs():
        enc_t, dec_t, cpu_t, sizes, exact = [], [], [], [], True
        for f in frames:
            c0 = time.process_time()
            t0 = time.perf_counter()
            blob = encode_depth(f.depth, codec)
            t1 = time.perf_counter()
            out = decode_depth(blob, codec)
            t2 = time.perf_counter()
            cpu_t.append(time.process_time() - c0)
            enc_t.append(t1 - t0)
            dec_t.append(t2 - t1)
            sizes.append(len(blob))
            exact &= bool(np.array_equal(out, f.depth))
        rows[codec.name] = {"ratio": raw / statistics.mean(sizes), "kB": statistics.mean(sizes) / 1000,
                            "enc_ms": ms(enc_t), "dec_ms": ms(dec_t), "cpu_ms": ms(cpu_t), "bit_exact": exact}
    png = rows["PNG16"]
    print("\n== depth codecs (same frames; ratio = raw 16-bit / compressed)")
    print(f"{'codec':12s} {'ratio':>6s} {'kB':>7s} {'enc ms':>7s} {'dec ms':>7s} {'e+d ms':>7s} {'e+d CPU':>7s} "
          f"{'size/PNG':>8s} {'speed/PNG':>9s} exact")
    for name, r in rows.items():
        r["size_vs_png"] = r["kB"] / png["kB"]
        r["speed_vs_png"] = png["cpu_ms"] / max(1e-6, r["cpu_ms"])
        print(f"{name:12s} {r['ratio']:6.2f} {r['kB']:7.1f} {r['enc_ms']:7.2f} {r['dec_ms']:7.2f} "
              f"{r['enc_ms'] + r['dec_ms']:7.2f} {r['cpu_ms']:7.2f} {r['size_vs_png']:8.2f} {r['speed_vs_png']:8.1f}x "
              f"{'yes' if r['bit_exact'] else 'NO'}")
    print("(ms: wall-clock medians; CPU: process CPU time of encode+decode, what an unloaded core would take)")
    print(f"chosen (best available): {best_depth_codec().name}; numpy/stdlib-only fallback: DELTA_ZLIB")
    jpeg = {}
    print("\n== JPEG (libjpeg-turbo via OpenCV)")
    for q in (40, 60, 80, 90):
        enc_t, dec_t, sizes = [], [], []
        for f in frames:
            t0 = time.perf_counter()
            b = encode_rgb(f.rgb, q)
            t1 = time.perf_counter()
            decode_rgb(b)
            t2 = time.perf_counter()
            enc_t.append(t1 - t0)
            dec_t.append(t2 - t1)
            sizes.append(len(b))
        jpeg[q] = {"kB": statistics.mean(sizes) / 1000, "enc_ms": ms(enc_t), "dec_ms": ms(dec_t)}
        print(f"q{q:<3d} {jpeg[q]['kB']:7.1f} kB  enc {jpeg[q]['enc_ms']:5.2f} ms  dec {jpeg[q]['dec_ms']:5.2f} ms")
    return {"depth": rows, "jpeg": jpeg}


# ----------------------------------------------------------------------------- 3
def frame_round_trip(f: Frame, codec: DepthCodec, writer: PacketWriter, key: bytes) -> tuple[float, float, int]:
    """Encode + fragment + pack, then parse + verify + reassemble + decode; returns (s, CPU s, datagrams)."""
    c0 = time.process_time()
    t0 = time.perf_counter()
    d = encode_depth(f.depth, codec)
    r = encode_rgb(f.rgb, 80)
    bodies = fragment_bundle(f.index, 0.0, int(codec), d, 1, r, frag_payload_size(writer.max_body))
    dgs = [writer.pack(MsgType.FRAG, b) for b in bodies]
    a = None
    for dg in dgs:
        h = parse_header(dg)
        if not verify(dg, h, key):
            raise AssertionError("tag mismatch")
        fh, p = parse_frag(h.body)
        if a is None:
            a = BundleAssembler(fh)
        a.add(fh, p)
        if not a.complete:
            a.try_repair()
    assert a is not None and a.complete
    db, rb = a.parts()
    depth = decode_depth(db, codec)
    decode_rgb(rb)
    dt = time.perf_counter() - t0
    cpu = time.process_time() - c0
    assert np.array_equal(depth, f.depth)
    return dt, cpu, len(dgs)


def bench_pipeline(frames: list[Frame]) -> dict[str, Any]:
    key = generate_key("uav1")
    w = PacketWriter("uav1", key.key_id, key.key)
    out = {}
    print("\n== one RGB-D frame: encode + fragment + reassemble + decode (one thread, JPEG q80)")
    for codec in (best_depth_codec(), DepthCodec.DELTA_ZLIB, DepthCodec.RVL):
        times, cpus, n = [], [], 0
        for _ in range(2):
            for f in frames:
                dt, cpu, n = frame_round_trip(f, codec, w, key.key)
                times.append(dt)
                cpus.append(cpu)
        r = out[codec.name] = {"median_ms": ms(times), "p95_ms": float(np.percentile(times, 95) * 1000),
                               "cpu_median_ms": ms(cpus), "datagrams": n}
        print(f"{codec.name:12s} wall median {r['median_ms']:5.2f} ms  p95 {r['p95_ms']:5.2f} ms   "
              f"CPU median {r['cpu_median_ms']:5.2f} ms  ({n} datagrams)   target <= 8 ms")
    return out


# ----------------------------------------------------------------------------- 3b
LOSS_MODELS = {"1% independent": (0.01, 1.0), "10% independent": (0.10, 1.0), "GE 10%, bursts 5": (0.10, 5.0)}


def _code_trials(parsed: list, loss: float, burst: float, trials: int, seed: int) -> tuple[float, float]:
    """(complete fraction, median decode CPU ms) of ``trials`` loss patterns over one bundle's fragments."""
    imp = Impairment(loss=loss, burst=burst, seed=seed)
    ok, cpu = 0, []
    for _ in range(trials):
        keep = [hp for hp in parsed if not imp._lose()]
        c0 = time.process_time()
        a = BundleAssembler(parsed[0][0])
        for h, p in keep:
            a.add(h, p)
            if not a.complete:
                a.try_repair()
        cpu.append(time.process_time() - c0)
        ok += a.complete
    return ok / trials, ms(cpu)


def bench_codes(frames: list[Frame], trials: int = 100) -> dict[str, Any]:
    """Erasure codes compared on one real VGA bundle: overhead, loss survived, encode/decode CPU per frame."""
    f = frames[0]
    d, r = encode_depth(f.depth, best_depth_codec()), encode_rgb(f.rgb, 80)
    S = frag_payload_size(PacketWriter("uav1", 1, b"k" * 32).max_body)
    configs = [(FEC_XOR2D, 0.0)] + [(c, o) for c in (FEC_RS, FEC_RAPTORQ) if c in available_codes()
                                    for o in (0.10, 0.20, 0.30)]
    print(f"\n== erasure codes on one VGA RGB-D bundle ({(len(d) + len(r)) / 1000:.0f} kB, "
          f"{-(-(len(d) + len(r)) // S)} data fragments of {S} B; {trials} loss patterns per cell, seeded)")
    print(f"{'code':8s} {'overhead':>8s} {'enc CPU ms':>10s} " + " ".join(f"{k:>22s}" for k in LOSS_MODELS)
          + "   (complete % / decode CPU ms)")
    out: dict[str, Any] = {}
    for code, overhead in configs:
        encs = []
        for _ in range(5):
            c0 = time.process_time()
            bodies = fragment_bundle(1, 0.0, int(best_depth_codec()), d, 1, r, S, code, overhead)
            encs.append(time.process_time() - c0)
        parsed = [parse_frag(memoryview(b)) for b in bodies]
        n = parsed[0][0].n_data
        row = {"overhead_pct": 100.0 * (len(bodies) - n) / n, "encode_cpu_ms": ms(encs)}
        for k, (loss, burst) in LOSS_MODELS.items():
            row[k] = _code_trials(parsed, loss, burst, trials, seed=17)
        out[f"{CODE_NAMES[code]} {row['overhead_pct']:.0f}%"] = row
        print(f"{CODE_NAMES[code]:8s} {row['overhead_pct']:7.1f}% {row['encode_cpu_ms']:10.2f} "
              + " ".join(f"{100 * row[k][0]:14.1f}% {row[k][1]:6.2f}" for k in LOSS_MODELS))
    return out


# ----------------------------------------------------------------------------- 4
def sender_role(args: argparse.Namespace) -> int:
    """Child process: stream frames from an .npz at ``--fps`` for ``--seconds``; print stats JSON."""
    data = np.load(args.npz)
    depths, rgbs = data["depth"], data["rgb"]
    link = LinkSender(LinkConfig(gcs=("127.0.0.1", args.port), settings=StreamSettings(max_kbps=args.max_kbps,
                                                                                       fps=args.fps),
                                 impair=parse_impair(args.impair), fec=args.fec), key=load_key_file(args.key))
    link.start()
    n = int(args.seconds * args.fps)
    t0 = time.monotonic()
    late = 0
    for i in range(n):
        due = t0 + i / args.fps
        wait = due - time.monotonic()
        if wait > 0:
            time.sleep(wait)
        elif wait < -0.5 / args.fps:
            late += 1
        k = i % len(depths)
        link.submit(Frame(index=i, timestamp=i / args.fps, depth=depths[k], rgb=rgbs[k]),
                    telemetry={"mode": "GUIDED", "armed": True, "battery_v": 15.0, "rel_alt": 1.5},
                    navigator={"state": "following"})
    link.flush(10.0)
    s = link.stats()
    link.close()
    s["late_submits"] = late
    s["cpu_s"] = time.process_time()
    s["impairment"] = s.get("impairment")
    print(json.dumps(s))
    return 0


def run_stream(npz: Path, key_path: Path, fps: float, seconds: float, impair: str | None,
               max_kbps: float, fec: int = FEC_RAPTORQ) -> dict[str, Any]:
    key = load_key_file(key_path)

    async def main() -> tuple[dict, dict]:
        rx = await start_receiver("127.0.0.1", 0, Keyring([key]), on_frame=None,
                                  config=ReceiverConfig(queue_size=4))
        cmd = [sys.executable, __file__, "--role", "sender", "--npz", str(npz), "--key", str(key_path),
               "--port", str(rx.address[1]), "--fps", str(fps), "--seconds", str(seconds),
               "--max-kbps", str(max_kbps), "--fec", str(fec)]
        if impair:
            cmd += ["--impair", impair]
        c0 = time.process_time()
        proc = await asyncio.create_subprocess_exec(*cmd, stdout=asyncio.subprocess.PIPE, cwd=str(ROOT))
        out, _ = await proc.communicate()
        await asyncio.sleep(1.0)
        await rx.drain(5.0)
        st = rx.stats()
        st["receiver_cpu_s"] = time.process_time() - c0
        assert rx.unaccounted() == 0
        await rx.close()
        return json.loads(out.decode().strip().splitlines()[-1]), st

    sent, st = asyncio.run(main())
    v = st["vehicles"]["uav1"]
    n = sent["frames_submitted"]
    return {
        "frames": n,
        "images_sent": sent["images_sent"],
        "sender_dropped": n - sent["images_sent"],
        "complete": v["frames_complete"],
        "complete_pct": 100.0 * v["frames_complete"] / n,
        "complete_of_sent_pct": 100.0 * v["frames_complete"] / max(1, sent["images_sent"]),
        "metadata_pct": 100.0 * v["metadata_received"] / n,
        "loss_pct": v["loss_pct"],
        "fec_recovered": v["fec_recovered"],
        "frames_rescued": v["frames_rescued"],
        "overhead_pct": 100.0 * sent["repair_datagrams"] / max(1, sent["data_datagrams"]),
        "adaptation": sent.get("adaptation"),
        "latency_ms_p50": v["latency_ms_p50"],
        "latency_ms_p95": v["latency_ms_p95"],
        "meta_latency_ms_p50": v["meta_latency_ms_p50"],
        "mbps": sent["bytes_sent"] * 8 / 1e6 / seconds,
        "jpeg_quality": sent["jpeg_quality"],
        "late_submits": sent["late_submits"],
        "sender_cpu_ms_per_frame": 1000.0 * sent["cpu_s"] / n,
        "receiver_cpu_ms_per_frame": 1000.0 * st["receiver_cpu_s"] / n,
        "sender_cpu_ms_per_image": 1000.0 * sent["cpu_s"] / max(1, sent["images_sent"]),
        "receiver_cpu_ms_per_image": 1000.0 * st["receiver_cpu_s"] / max(1, sent["images_sent"]),
        "receiver": {k: v[k] for k in ("datagrams_received", "datagrams_lost", "replayed", "auth_failures",
                                       "malformed", "frames_dropped_slow", "frames_incomplete")},
        "impairment": sent.get("impairment"),
    }


def bench_stream(frames: list[Frame], seconds: float, codes: list[int]) -> dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="bench-link-") as d:
        return _bench_stream(frames, seconds, Path(d), codes)


STREAM_CASES = [  # (name, --impair spec, sender's max_kbps)
    ("no loss", None, 200_000.0),
    ("1% loss", "loss=0.01,reorder=0.02,dup=0.01,seed=1", 200_000.0),
    ("10% loss", "loss=0.10,reorder=0.02,dup=0.01,corrupt=0.001,seed=2", 200_000.0),
    ("GE 10%/5", "loss=0.10,burst=5,seed=3", 200_000.0),
    ("4 Mbit/s + GE 10%/5", "loss=0.10,burst=5,rate=4000,queue=200,jitter=5,seed=4", 20_000.0),
]


def _bench_stream(frames: list[Frame], seconds: float, tmp: Path, codes: list[int]) -> dict[str, Any]:
    npz = tmp / "frames.npz"
    np.savez(npz, depth=np.stack([f.depth for f in frames]), rgb=np.stack([f.rgb for f in frames]))
    key_path = write_key_file(generate_key("uav1"), tmp / "uav1.key")
    out: dict[str, Any] = {}
    print(f"\n== one vehicle, 30 frames/s over loopback UDP for {seconds:g} s (sender in its own process)")
    print(f"{'code':8s} {'case':20s} {'complete':>9s} {'of sent':>8s} {'metadata':>9s} {'loss':>6s} {'ovh':>6s} "
          f"{'rescued':>7s} {'Mbit/s':>7s} {'lat p50/p95 ms':>15s} {'CPU ms/frame tx/rx':>18s} {'per image':>11s}")
    for code in codes:
        for name, imp, cap in STREAM_CASES:
            r = run_stream(npz, key_path, 30.0, seconds, imp, cap, code)
            out[f"{CODE_NAMES[code]} {name}"] = r
            print(f"{CODE_NAMES[code]:8s} {name:20s} {r['complete_pct']:8.2f}% {r['complete_of_sent_pct']:7.2f}% "
                  f"{r['metadata_pct']:8.2f}% {r['loss_pct']:5.2f}% {r['overhead_pct']:5.1f}% {r['frames_rescued']:7d} "
                  f"{r['mbps']:7.1f} {r['latency_ms_p50'] or 0:7.1f}/{r['latency_ms_p95'] or 0:<7.1f} "
                  f"{r['sender_cpu_ms_per_frame']:8.2f}/{r['receiver_cpu_ms_per_frame']:.2f} "
                  f"{r['sender_cpu_ms_per_image']:6.2f}/{r['receiver_cpu_ms_per_image']:.2f}")
    print("targets (#22): uncapped, 10 % independent >= 99 % complete, GE 10 %/5 >= 95 %, overhead <= 30 %, "
          "metadata >= 99.9 %, 1 % = 100 %; 4 Mbit/s + GE: >= 90 % of sent complete, latency p95 <= 300 ms; "
          "CPU per frame at 1 % <= 1.5x link v2's (bench/bench_link.py at e53d273.. d5a0d25)")
    return out


# ----------------------------------------------------------------------------- 5
def rss_kb() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def bench_fuzz(n: int) -> dict[str, Any]:
    before = rss_kb()
    results = []
    for i, insecure in enumerate((False, True)):
        r = fuzz_receiver(n // 2, seed=100 + i, insecure=insecure)
        r.pop("stats")
        results.append(r)
    after = rss_kb()
    out = {
        "datagrams": sum(r["datagrams"] for r in results),
        "escaped_exceptions": sum(r["escaped_exceptions"] for r in results),
        "internal_errors": sum(r["internal_errors"] for r in results),
        "unaccounted": sum(r["unaccounted"] for r in results),
        "max_pending_bytes": max(r["max_pending_bytes"] for r in results),
        "pending_cap_bytes": results[0]["pending_cap_bytes"],
        "frames_decoded": sum(r["frames_decoded"] for r in results),
        "rss_growth_kB": after - before,
        "us_per_datagram": statistics.mean(r["us_per_datagram"] for r in results),
    }
    print(f"\n== fuzz: {out['datagrams']} random/mutated/re-signed datagrams (secure + insecure receivers)")
    print(f"escaped exceptions {out['escaped_exceptions']}, internal errors {out['internal_errors']}, "
          f"unaccounted {out['unaccounted']}, frames decoded {out['frames_decoded']}, "
          f"max reassembly memory {out['max_pending_bytes'] / 1e6:.2f} MB (cap {out['pending_cap_bytes'] / 1e6:.1f} MB"
          f" per vehicle), RSS growth {out['rss_growth_kB'] / 1024:.1f} MB, {out['us_per_datagram']:.1f} us/datagram")
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--frames", type=int, default=16, help="distinct frames for the codec and stream tests")
    p.add_argument("--seconds", type=float, default=10.0, help="duration of each streaming case")
    p.add_argument("--fuzz", type=int, default=100_000, help="fuzzed datagrams")
    p.add_argument("--json", default=None, help="write all figures here")
    p.add_argument("--skip-stream", action="store_true")
    # child role (internal)
    p.add_argument("--role", default="bench", choices=["bench", "sender"], help=argparse.SUPPRESS)
    p.add_argument("--npz", help=argparse.SUPPRESS)
    p.add_argument("--key", help=argparse.SUPPRESS)
    p.add_argument("--port", type=int, help=argparse.SUPPRESS)
    p.add_argument("--fps", type=float, default=30.0, help=argparse.SUPPRESS)
    p.add_argument("--impair", default=None, help=argparse.SUPPRESS)
    p.add_argument("--max-kbps", type=float, default=200_000.0, help=argparse.SUPPRESS)
    p.add_argument("--fec", type=int, default=FEC_RAPTORQ, help=argparse.SUPPRESS)
    p.add_argument("--codes", default="xor2d,raptorq", help="codes of the streaming cases (xor2d, rs, raptorq)")
    p.add_argument("--trials", type=int, default=100, help="loss patterns per cell of the code comparison")
    args = p.parse_args(argv)
    if args.role == "sender":
        return sender_role(args)
    frames, origin = load_frames(args.frames)
    print(f"frames: {origin}; machine: {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f} (figures are noisy)")
    results: dict[str, Any] = {"frames": origin}
    results["codecs"] = bench_codecs(frames)
    results["pipeline"] = bench_pipeline(frames)
    results["fec_codes"] = bench_codes(frames, args.trials)
    if not args.skip_stream:
        codes = [{v: k for k, v in CODE_NAMES.items()}[c.strip()] for c in args.codes.split(",")]
        results["stream"] = bench_stream(frames, args.seconds, codes)
    if args.fuzz:
        results["fuzz"] = bench_fuzz(args.fuzz)
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2, default=float) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
