version: bc-arm7-s1-15000
trained: true
seed: 1
backbone: backbone.pt
policy: policy.pt
words: words.txt
decoders:
  arm7: decoders/arm7.pt
history_window_s: 1
note: "direct behaviour cloning by `anyact train bc` (bc_arm7.yaml): its latent tokens are always 0 and carry nothing"
