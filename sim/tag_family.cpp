#include "sim/tag_family.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

namespace aspectlab::sim {

struct TagFamily::Impl {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
};

TagFamily::TagFamily() : impl_(std::make_unique<Impl>()) {
  apriltag_detector_add_family(impl_->detector, impl_->family);
  impl_->detector->quad_decimate = 2.0f;           // 4x fewer pixels, same hit rate (notes)
  impl_->detector->qtp.min_white_black_diff = 20;  // faster on synthetic images (notes)
  impl_->detector->nthreads = 1;
}

TagFamily::~TagFamily() {
  apriltag_detector_destroy(impl_->detector);
  tag36h11_destroy(impl_->family);
}

cv::Mat TagFamily::render(int id, int cell_px) const {
  if (id < 0 || id >= int(impl_->family->ncodes)) throw std::out_of_range("tag36h11 has no id " + std::to_string(id));
  image_u8_t* img = apriltag_to_image(impl_->family, id);
  cv::Mat cells(img->height, img->width, CV_8UC1, img->buf, std::size_t(img->stride));
  cv::Mat out;
  cv::resize(cells, out, cv::Size(), cell_px, cell_px, cv::INTER_NEAREST);
  image_u8_destroy(img);
  return out;
}

std::vector<TagDetection> TagFamily::detect(const cv::Mat& grey, double min_margin) const {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("detect: expected an 8-bit grey image");
  cv::Mat g = grey.isContinuous() ? grey : grey.clone();
  image_u8_t im{g.cols, g.rows, int(g.step), g.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &im);
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* d;
    zarray_get(found, i, &d);
    if (d->decision_margin < min_margin) continue;
    TagDetection t;
    t.id = d->id;
    t.decision_margin = d->decision_margin;
    t.center = {d->c[0] - 0.5, d->c[1] - 0.5};
    for (auto& p : d->p) t.corners.emplace_back(p[0] - 0.5, p[1] - 0.5);
    out.push_back(std::move(t));
  }
  apriltag_detections_destroy(found);
  return out;
}

}  // namespace aspectlab::sim
