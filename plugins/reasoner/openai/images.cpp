#include "images.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bcse::reasoner_openai {
namespace {

cv::Mat bgr_of(const ColorImage& img) {
  if (img.empty() || img.channels != 3) throw std::runtime_error("reasoner.openai: frames need an RGB colour image");
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::string encode(const cv::Mat& bgr, int quality) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".jpg", bgr, buf, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("reasoner.openai: JPEG encoding failed");
  return std::string(buf.begin(), buf.end());
}

void write_image(const std::filesystem::path& file, const cv::Mat& bgr) {
  if (!cv::imwrite(file.string(), bgr)) throw std::runtime_error("reasoner.openai: cannot write " + file.string());
}

}  // namespace

Rect crop_rect(const ColorImage& img, const Box2D* box, int min_side) {
  if (!box) return {0, 0, img.width, img.height};
  double x0 = std::clamp(box->x0, 0.0, double(img.width)), x1 = std::clamp(box->x1, 0.0, double(img.width));
  double y0 = std::clamp(box->y0, 0.0, double(img.height)), y1 = std::clamp(box->y1, 0.0, double(img.height));
  auto grow = [](double& a, double& b, double limit, double side) {
    if (b - a >= side) return;
    const double c = 0.5 * (a + b);
    a = std::clamp(c - side / 2, 0.0, std::max(0.0, limit - side));
    b = std::min(limit, a + side);
  };
  grow(x0, x1, img.width, std::min<double>(min_side, img.width));
  grow(y0, y1, img.height, std::min<double>(min_side, img.height));
  Rect r{int(std::floor(x0)), int(std::floor(y0)), 0, 0};
  r.w = std::max(1, int(std::ceil(x1)) - r.x);
  r.h = std::max(1, int(std::ceil(y1)) - r.y);
  return r;
}

EncodedImage encode_jpeg(const ColorImage& img, const Rect& crop, int max_side, int quality) {
  cv::Mat bgr = bgr_of(img)(cv::Rect(crop.x, crop.y, crop.w, crop.h));
  const double s = std::min(1.0, double(max_side) / std::max(crop.w, crop.h));
  cv::Mat sent;
  if (s < 1.0)
    cv::resize(bgr, sent, cv::Size(std::max(1, int(std::lround(crop.w * s))), std::max(1, int(std::lround(crop.h * s)))),
               0, 0, cv::INTER_AREA);
  else
    sent = bgr;
  return {encode(sent, quality), sent.cols, sent.rows, crop};
}

std::vector<EncodedImage> encode_frames(const std::vector<const ColorImage*>& frames, int max_side, int quality) {
  std::vector<EncodedImage> out(frames.size());
  cv::parallel_for_(cv::Range(0, int(frames.size())), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i)
      out[std::size_t(i)] = encode_jpeg(*frames[std::size_t(i)], crop_rect(*frames[std::size_t(i)], nullptr),
                                        max_side, quality);
  });
  return out;
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += t[v >> 18], out += t[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += t[v >> 18], out += t[(v >> 12) & 63], out += t[(v >> 6) & 63], out += '=';
  }
  return out;
}

ColorImage with_marker(const ColorImage& img, const Pixel& px) {
  ColorImage out = img;
  cv::Mat rgb(out.height, out.width, CV_8UC3, out.data.data());
  const int r = std::max(6, std::min(img.width, img.height) / 40);
  const cv::Point c(int(std::lround(px.u)), int(std::lround(px.v)));
  cv::circle(rgb, c, r, cv::Scalar(255, 0, 0), 2, cv::LINE_AA);
  cv::drawMarker(rgb, c, cv::Scalar(255, 0, 0), cv::MARKER_CROSS, r, 1, cv::LINE_AA);
  return out;
}

void write_annotated(const std::filesystem::path& file, const ColorImage& img, const Box2D* box, const Pixel* px) {
  cv::Mat bgr = bgr_of(img);
  if (box)
    cv::rectangle(bgr, cv::Point(int(box->x0), int(box->y0)), cv::Point(int(box->x1) - 1, int(box->y1) - 1),
                  cv::Scalar(0, 200, 255), 2);
  if (px) {
    const cv::Point c(int(std::lround(px->u)), int(std::lround(px->v)));
    cv::circle(bgr, c, 7, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    cv::drawMarker(bgr, c, cv::Scalar(0, 0, 255), cv::MARKER_CROSS, 12, 2, cv::LINE_AA);
  }
  write_image(file, bgr);
}

void write_contact_sheet(const std::filesystem::path& file, const std::vector<EncodedImage>& frames,
                         const std::vector<std::size_t>& indices) {
  if (frames.empty()) return;
  const int cols = std::min<int>(12, int(frames.size())), rows = (int(frames.size()) + cols - 1) / cols;
  const int tw = 160;
  const int th = std::max(1, int(std::lround(double(tw) * frames[0].height / frames[0].width)));
  cv::Mat sheet(rows * th, cols * tw, CV_8UC3, cv::Scalar(0, 0, 0));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const cv::Mat img = cv::imdecode(cv::Mat(1, int(frames[i].jpeg.size()), CV_8UC1,
                                             const_cast<char*>(frames[i].jpeg.data())),
                                     cv::IMREAD_COLOR);
    cv::Mat thumb;
    cv::resize(img, thumb, cv::Size(tw, th), 0, 0, cv::INTER_AREA);
    cv::putText(thumb, std::to_string(indices[i]), cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    thumb.copyTo(sheet(cv::Rect(int(i % cols) * tw, int(i / cols) * th, tw, th)));
  }
  write_image(file, sheet);
}

}  // namespace bcse::reasoner_openai
