// The chat-completions transport: POST with timeouts, retries with exponential
// backoff, and an on-disk cache keyed by the SHA-256 of the request body (the
// API key travels in a header, so it is never part of a key or a cached file).
// cpp-httplib stays inside client.cpp.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace bcse::reasoner_openai {

struct ClientOptions {
  std::string endpoint;        ///< base URL, e.g. http://127.0.0.1:8000/v1
  std::string api_key;         ///< empty: no Authorization header; kept in memory only
  double timeout_s = 120;      ///< connect, read and write timeout of one attempt
  int retries = 2;             ///< attempts after the first
  double backoff_s = 1.0;      ///< wait before retry i is backoff * 2^i
};

enum class CacheMode { Off, Use, Replay };  ///< Use: read and write; Replay: read only, a miss is an error

struct Response {
  std::string body;     ///< the server's JSON answer
  int attempts = 0;     ///< HTTP attempts made (0 when served from the cache)
  double latency_ms = 0;
  bool cached = false;
  std::string key;      ///< hex SHA-256 of the request body
};

std::string sha256_hex(const std::string& data);

class ChatClient {
 public:
  ChatClient(ClientOptions o, std::filesystem::path cache_dir, CacheMode mode);
  /// Sends one request body; throws std::runtime_error naming the URL, the
  /// attempts made and the last failure (never the key).
  Response post(const std::string& body) const;
  const std::string& url() const { return url_; }
  /// For tests: replaces the sleep between attempts.
  std::function<void(double seconds)> sleep;

 private:
  ClientOptions o_;
  std::filesystem::path cache_dir_;
  CacheMode mode_;
  std::string base_, path_, url_;
};

}  // namespace bcse::reasoner_openai
