"""Third-party object classification with Haar cascades (thesis 5.2.2).

- :func:`classify_roi` (run time): which intruder class is an object's RGB region, with the
  shipped cascades in ``gcs/models`` (``cv2.CascadeClassifier``);
- :mod:`gcs.classify.fusion`: the classifier the intruder detector uses: a 3D size opinion
  fused with the cascades (:func:`~gcs.classify.fusion.default_classifier`);
- :mod:`gcs.classify.train`: a trainer that writes OpenCV cascade XML (Gentle AdaBoost over
  Haar stumps, negative mining), since OpenCV 5 ships no ``opencv_traincascade``;
- :mod:`gcs.classify.data`: simulator-rendered training and test regions;
- :mod:`gcs.classify.evaluate`, :mod:`gcs.classify.cli`: ``python -m gcs train-cascade`` /
  ``eval-cascade``.
"""

from gcs.classify.runtime import RoiClassifier, classify_roi

__all__ = ["RoiClassifier", "classify_roi"]
