// The model's answers: JSON extracted from the message, checked against the
// shape each op expects, and coordinates mapped from the model's convention
// back to pixels of the full image.
#pragma once

#include "images.hpp"

#include <bcse/roles/reasoner.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace bcse::reasoner_openai {

/// How the model writes image coordinates: Qwen3-VL's 0-1000 grid, absolute
/// pixels of the image it was sent (Qwen2.5-VL), or fractions 0-1.
enum class Convention { Grid1000, Pixels, Unit };
Convention parse_convention(const std::string& name);
/// The phrase the prompts use for the convention.
std::string describe(Convention c, int sent_width, int sent_height);

/// Thrown for an answer that does not have the expected shape; the message is
/// quoted back to the model in the one retry.
struct BadAnswer : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The JSON object in a message (code fences and text around it are dropped).
nlohmann::json extract_json(const std::string& content);

EventRecord parse_record(const nlohmann::json& j);
Selection parse_select(const nlohmann::json& j);
/// Box in full-image pixels, or nullopt for found = false.
std::optional<Box2D> parse_locate(const nlohmann::json& j, Convention c, const EncodedImage& sent);
std::optional<Pixel> parse_point(const nlohmann::json& j, Convention c, const EncodedImage& sent);
bool parse_verify(const nlohmann::json& j);

/// A model coordinate -> full-image pixel through the sent image's crop.
Pixel to_full_image(double x, double y, Convention c, const EncodedImage& sent);

/// The JSON schema of each op's answer (for response_format json_schema).
nlohmann::json answer_schema(const std::string& op);

}  // namespace bcse::reasoner_openai
