"""Haar cascade training that writes OpenCV cascade XML (``opencv_traincascade`` semantics)."""

from gcs.classify.train.boost import BoostParams, train_stage
from gcs.classify.train.samples import SampleError, load_negative_images, load_positives
from gcs.classify.train.trainer import TrainParams, TrainReport, train_cascade

__all__ = [
    "BoostParams",
    "SampleError",
    "TrainParams",
    "TrainReport",
    "load_negative_images",
    "load_positives",
    "train_cascade",
    "train_stage",
]
