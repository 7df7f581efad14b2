version: policy-s1-3000
trained: true
seed: 1
backbone: backbone.pt
policy: policy.pt
words: words.txt
decoders:
  arm6: decoders/arm6.pt
  arm7: decoders/arm7.pt
  diff_drive: decoders/diff_drive.pt
  planar_nav: decoders/planar_nav.pt
history_window_s: 1
note: "the latent policy trained on arm7's Spatial demos (policy.yaml), and on it, frozen, a decoder per robot trained on that robot's own demos (decoders/<robot>.yaml); lam/ is the latent action model that labelled them, for labelling a new robot's demos; scripts/train_models.sh makes it"
