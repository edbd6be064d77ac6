#include "client.hpp"

#include <httplib.h>
#include <openssl/evp.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace bcse::reasoner_openai {

std::string sha256_hex(const std::string& data) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (!EVP_Digest(data.data(), data.size(), md, &n, EVP_sha256(), nullptr))
    throw std::runtime_error("reasoner.openai: SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < n; ++i) s += hex[md[i] >> 4], s += hex[md[i] & 15];
  return s;
}

ChatClient::ChatClient(ClientOptions o, std::filesystem::path cache_dir, CacheMode mode)
    : o_(std::move(o)), cache_dir_(std::move(cache_dir)), mode_(mode) {
  sleep = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  const auto scheme = o_.endpoint.find("://");
  if (scheme == std::string::npos || o_.endpoint.size() <= scheme + 3)
    throw std::invalid_argument("reasoner.openai: endpoint '" + o_.endpoint +
                                "' is not a URL like http://127.0.0.1:8000/v1");
  const auto slash = o_.endpoint.find('/', scheme + 3);
  base_ = o_.endpoint.substr(0, slash);
  path_ = slash == std::string::npos ? "" : o_.endpoint.substr(slash);
  while (!path_.empty() && path_.back() == '/') path_.pop_back();
  path_ += "/chat/completions";
  url_ = base_ + path_;
  if (mode_ != CacheMode::Off && cache_dir_.empty())
    throw std::invalid_argument("reasoner.openai: the cache needs a cache_dir");
}

Response ChatClient::post(const std::string& body) const {
  Response r;
  r.key = sha256_hex(body);
  const std::filesystem::path file = cache_dir_ / (r.key + ".json");
  if (mode_ != CacheMode::Off && std::filesystem::exists(file)) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    r.body = ss.str();
    r.cached = true;
    return r;
  }
  if (mode_ == CacheMode::Replay)
    throw std::runtime_error("reasoner.openai: cache replay: no cached answer " + r.key + " in " + cache_dir_.string() +
                             " (the request differs from every recorded one)");

  httplib::Client cli(base_);
  const auto sec = std::chrono::duration<double>(o_.timeout_s);
  cli.set_connection_timeout(std::chrono::duration_cast<std::chrono::microseconds>(sec));
  cli.set_read_timeout(std::chrono::duration_cast<std::chrono::microseconds>(sec));
  cli.set_write_timeout(std::chrono::duration_cast<std::chrono::microseconds>(sec));
  httplib::Headers headers;
  if (!o_.api_key.empty()) headers.emplace("Authorization", "Bearer " + o_.api_key);

  std::string last;
  const auto t0 = std::chrono::steady_clock::now();
  for (int attempt = 0; attempt <= o_.retries; ++attempt) {
    if (attempt > 0) sleep(o_.backoff_s * std::pow(2.0, attempt - 1));
    ++r.attempts;
    auto res = cli.Post(path_, headers, body, "application/json");
    if (!res) {
      last = res.error() == httplib::Error::Read ? "no answer within the timeout of " + std::to_string(o_.timeout_s) + " s"
             : res.error() == httplib::Error::Connection ? "cannot connect (refused or unreachable)"
                                                         : "transport error: " + httplib::to_string(res.error());
      continue;
    }
    if (res->status == 200) {
      r.body = res->body;
      r.latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (mode_ == CacheMode::Use) {
        std::filesystem::create_directories(cache_dir_);
        const auto tmp = file.string() + ".tmp";
        std::ofstream(tmp, std::ios::binary) << r.body;
        std::filesystem::rename(tmp, file);  // whole files only, even when runs share the cache
      }
      return r;
    }
    last = "HTTP " + std::to_string(res->status) + ": " + res->body.substr(0, 300);
    if (res->status != 429 && res->status < 500) break;  // the request itself is wrong: retrying cannot help
  }
  throw std::runtime_error("reasoner.openai: POST " + url_ + " failed after " + std::to_string(r.attempts) +
                           (r.attempts == 1 ? " attempt: " : " attempts: ") + last);
}

}  // namespace bcse::reasoner_openai
