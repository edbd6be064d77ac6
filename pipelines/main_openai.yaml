# The main job with a real multimodal LLM instead of the simulation oracle:
# one line switches the reasoner; the endpoint, model and the rest are params
# (see README, "Serving Qwen3-VL"). Answers are cached by request hash, so a
# rerun replays offline exactly:
#   bcse run pipelines/main_openai.yaml --set reasoner.endpoint=http://127.0.0.1:8000/v1
extends: main.yaml
name: main_openai
description: The main job with reasoner.openai (an OpenAI-compatible VLM endpoint, Qwen3-VL by default).
stages:
  reasoner:
    plugin: reasoner.openai
    params: {cache: use, cache_dir: runs/openai-cache}
