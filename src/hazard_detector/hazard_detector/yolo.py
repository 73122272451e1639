"""Run the exported YOLO detector: letterbox, forward, decode, class-wise NMS.

The forward pass runs on onnxruntime (one intra-op thread) where it is installed, else on
OpenCV DNN. On this project's two cores, with the sim and the other nodes busy, onnxruntime
took a median of 19.5 ms (p99 24.7 ms) per 320x320 frame against OpenCV DNN's 26.8 ms
(p99 40.0 ms), and a second thread made both worse.

ROS-free and free of torch and ultralytics: the model is the ONNX export of an ultralytics
detection network (fixed 1x3xSxS input, RGB in [0, 1], letterboxed with pad value 114) whose
single output is (1, 4 + nc, N): box centre x, centre y, width, height in input pixels, then
one score per class (already sigmoid-activated). The post-processing mirrors ultralytics'
(`LetterBox`, `non_max_suppression` with best class only, `scale_boxes`), which a test checks
against ultralytics' own predictions on the same image.

The class names and input size come from the sidecar `<model>.json` written by
`hazard_detector_tools.train_detector`.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np

PAD_VALUE = 114


@dataclass(frozen=True)
class YoloBox:
    """One detection: class, confidence and box in pixels of the original image."""

    cls: int
    name: str
    confidence: float
    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def xywh(self) -> tuple[int, int, int, int]:
        """Integer pixel box (x, y, width, height), as for a RegionOfInterest."""
        x, y = int(np.floor(self.x0)), int(np.floor(self.y0))
        return x, y, max(1, int(np.ceil(self.x1)) - x), max(1, int(np.ceil(self.y1)) - y)

    @property
    def bottom_centre(self) -> tuple[float, float]:
        return ((self.x0 + self.x1) / 2.0, self.y1)

    @property
    def centre(self) -> tuple[float, float]:
        return ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0)


@dataclass(frozen=True)
class Letterbox:
    """How an image was fitted into the square network input."""

    gain: float
    pad_x: int
    pad_y: int
    new_w: int
    new_h: int


def letterbox(rgb: np.ndarray, size: int) -> tuple[np.ndarray, Letterbox]:
    """Resize `rgb` to fit `size`x`size` keeping its aspect ratio, pad the rest with 114."""
    h, w = rgb.shape[:2]
    r = min(size / h, size / w)
    new_w, new_h = max(round(w * r), 1), max(round(h * r), 1)
    dw, dh = (size - new_w) / 2, (size - new_h) / 2
    img = rgb if (w, h) == (new_w, new_h) else cv2.resize(rgb, (new_w, new_h),
                                                          interpolation=cv2.INTER_LINEAR)
    top, bottom = round(dh - 0.1), round(dh + 0.1)
    left, right = round(dw - 0.1), round(dw + 0.1)
    img = cv2.copyMakeBorder(img, top, bottom, left, right, cv2.BORDER_CONSTANT,
                             value=(PAD_VALUE, PAD_VALUE, PAD_VALUE))
    return img, Letterbox(r, left, top, new_w, new_h)


def blob_from(rgb_square: np.ndarray) -> np.ndarray:
    """NCHW float32 in [0, 1] from an HxWx3 uint8 RGB image."""
    return np.ascontiguousarray(rgb_square.transpose(2, 0, 1)[None], dtype=np.float32) / 255.0


def decode(output: np.ndarray, box: Letterbox, image_shape: tuple[int, int], names: Sequence[str],
           conf_threshold: float = 0.25, iou_threshold: float = 0.45,
           max_det: int = 300) -> list[YoloBox]:
    """Turn the raw (1, 4 + nc, N) output into boxes in the original image's pixels.

    Best class per candidate, confidence threshold, class-wise NMS (cv2.dnn.NMSBoxesBatched),
    then undo the letterbox and clip to the image.
    """
    pred = np.asarray(output, np.float32)
    if pred.ndim == 3:
        pred = pred[0]
    nc = pred.shape[0] - 4
    if nc <= 0:
        raise ValueError(f'unexpected YOLO output shape {tuple(output.shape)}: need (1, 4 + nc, N)')
    if len(names) != nc:
        raise ValueError(f'the model has {nc} classes but {len(names)} class names were given')
    pred = pred.T  # (N, 4 + nc)
    scores = pred[:, 4:]
    cls = scores.argmax(1)
    conf = scores[np.arange(len(cls)), cls]
    keep = conf > conf_threshold
    if not keep.any():
        return []
    xywh, conf, cls = pred[keep, :4], conf[keep], cls[keep]
    x0, y0 = xywh[:, 0] - xywh[:, 2] / 2, xywh[:, 1] - xywh[:, 3] / 2
    rects = np.stack([x0, y0, xywh[:, 2], xywh[:, 3]], 1).astype(np.float64)
    idx = cv2.dnn.NMSBoxesBatched(rects.tolist(), conf.astype(float).tolist(),
                                  cls.astype(int).tolist(), conf_threshold, iou_threshold)
    idx = np.asarray(idx, int).reshape(-1)
    idx = idx[np.argsort(-conf[idx], kind='stable')][:max_det]
    h, w = image_shape
    gx, gy = box.new_w / w, box.new_h / h
    out = []
    for i in idx:
        bx0 = float(np.clip((rects[i, 0] - box.pad_x) / gx, 0, w))
        by0 = float(np.clip((rects[i, 1] - box.pad_y) / gy, 0, h))
        bx1 = float(np.clip((rects[i, 0] + rects[i, 2] - box.pad_x) / gx, 0, w))
        by1 = float(np.clip((rects[i, 1] + rects[i, 3] - box.pad_y) / gy, 0, h))
        out.append(YoloBox(int(cls[i]), names[int(cls[i])], float(conf[i]), bx0, by0, bx1, by1))
    return out


def read_sidecar(model_path: str | Path) -> dict:
    """The `<model>.json` beside the ONNX file: classes and input size."""
    sidecar = Path(model_path).with_suffix('.json')
    try:
        data = json.loads(sidecar.read_text(encoding='utf-8'))
    except OSError as e:
        raise ValueError(f'{sidecar}: cannot read the model\'s class list: {e}') from e
    except json.JSONDecodeError as e:
        raise ValueError(f'{sidecar}: malformed JSON: {e}') from e
    if not isinstance(data, dict) or not isinstance(data.get('classes'), list):
        raise ValueError(f'{sidecar}: expected {{"classes": [...], "imgsz": N}}')
    classes = data['classes']
    if not classes or not all(isinstance(c, str) and c for c in classes) \
            or len(set(classes)) != len(classes):
        raise ValueError(f'{sidecar}: classes must be distinct, non-empty names, got {classes!r}')
    imgsz = data.get('imgsz', 320)
    if isinstance(imgsz, bool) or not isinstance(imgsz, int) or not 32 <= imgsz <= 4096 \
            or imgsz % 32:
        raise ValueError(f'{sidecar}: imgsz must be a multiple of 32 in [32, 4096], got {imgsz!r}')
    digest = data.get('onnx_sha256')
    if digest is not None and (not isinstance(digest, str) or len(digest) != 64):
        raise ValueError(f'{sidecar}: onnx_sha256 must be 64 hex digits, got {digest!r}')
    return data


def check_digest(model_path: str | Path, expected: str | None) -> None:
    """Raise ValueError when the ONNX file is not the one its sidecar describes."""
    if expected is None:
        return
    actual = hashlib.sha256(Path(model_path).read_bytes()).hexdigest()
    if actual != expected.lower():
        raise ValueError(f'YOLO model {model_path} is not the model its class list describes '
                         f'(sha256 {actual[:12]}..., the sidecar expects {expected[:12]}...): '
                         'corrupt, truncated or replaced')


BACKENDS = ('auto', 'onnxruntime', 'opencv')


def _onnxruntime_available() -> bool:
    try:
        import onnxruntime  # noqa: F401
    except ImportError:
        return False
    return True


class _OrtNet:
    """The forward pass on onnxruntime, with OpenCV DNN's setInput/forward shape."""

    def __init__(self, path: Path, threads: int):
        import onnxruntime

        options = onnxruntime.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        options.log_severity_level = 3  # errors come back as exceptions, with their reason
        self._session = onnxruntime.InferenceSession(str(path), options,
                                                     providers=['CPUExecutionProvider'])
        self._input = self._session.get_inputs()[0].name
        self._blob = None

    def setInput(self, blob: np.ndarray) -> None:  # noqa: N802 - OpenCV's name
        self._blob = blob

    def forward(self) -> np.ndarray:
        return self._session.run(None, {self._input: self._blob})[0]


class YoloDetector:
    """An ONNX YOLO detector on the CPU (onnxruntime, or OpenCV DNN)."""

    def __init__(self, model_path: str | Path, conf_threshold: float = 0.25,
                 iou_threshold: float = 0.45, imgsz: int | None = None,
                 names: Sequence[str] | None = None, backend: str = 'auto', threads: int = 1):
        path = Path(model_path)
        if not path.is_file():
            raise ValueError(f'YOLO model {path} not found')
        meta = {'classes': list(names)} if names is not None else read_sidecar(path)
        check_digest(path, meta.get('onnx_sha256'))
        self.names: tuple[str, ...] = tuple(meta['classes'])
        self.imgsz = int(imgsz or meta.get('imgsz', 320))
        self.conf_threshold, self.iou_threshold = float(conf_threshold), float(iou_threshold)
        self.path = path
        if backend not in BACKENDS:
            raise ValueError(f'YOLO backend must be one of {", ".join(BACKENDS)}, got {backend!r}')
        if backend == 'auto':
            backend = 'onnxruntime' if _onnxruntime_available() else 'opencv'
        self.backend = backend
        engine = 'onnxruntime' if backend == 'onnxruntime' else 'OpenCV DNN'
        try:
            if backend == 'onnxruntime':
                self._net = _OrtNet(path, threads)
            else:
                self._net = cv2.dnn.readNetFromONNX(str(path))
        except Exception as e:  # noqa: BLE001 - each engine has its own error types
            raise ValueError(f'YOLO model {path} cannot be loaded by {engine} (not a complete '
                             f'ONNX file?): {_last_line(e)}') from e
        try:
            out = self.forward(np.zeros((self.imgsz, self.imgsz, 3), np.uint8))  # warm up
        except Exception as e:  # noqa: BLE001
            raise ValueError(f'YOLO model {path} does not run on a {self.imgsz}x{self.imgsz} '
                             f'input (imgsz of its class list) on {engine}: {_last_line(e)}') from e
        if out.ndim != 3 or out.shape[1] != 4 + len(self.names):
            raise ValueError(f'YOLO model {path}: output shape {out.shape} does not match '
                             f'{len(self.names)} classes')

    def forward(self, rgb_square: np.ndarray) -> np.ndarray:
        """The raw network output for a letterboxed SxS RGB image."""
        self._net.setInput(blob_from(rgb_square))
        return np.asarray(self._net.forward())

    def detect(self, rgb: np.ndarray, conf_threshold: float | None = None) -> list[YoloBox]:
        """Detections in the HxWx3 uint8 RGB image `rgb`, most confident first."""
        square, box = letterbox(rgb, self.imgsz)
        raw = self.forward(square)
        conf = self.conf_threshold if conf_threshold is None else conf_threshold
        return decode(raw, box, rgb.shape[:2], self.names, conf, self.iou_threshold)


def _last_line(error: Exception) -> str:
    lines = str(error).strip().splitlines()
    return ' '.join(lines[-1].split())[:300] if lines else type(error).__name__
