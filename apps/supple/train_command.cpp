// supple train --category C --module locnet|eraser|filter|mounter|joints|zoom [--steps N] [--resume] -o models/C
#include <malloc.h>

#include <iostream>

#include "commands.h"
#include "shape_options.h"
#include "train/trainer.h"

namespace supple::cli {

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  auto category = std::make_shared<std::string>();
  auto profile = std::make_shared<std::string>("standard");
  CLI::App* cmd = app.add_subcommand("train", "train a SUPPLE module on generated shapes (CPU, or CUDA when present)");
  cmd->add_option("--category", *category, "body | hand | quadruped")->required();
  cmd->add_option("--module", o->module, "locnet | eraser | filter | mounter | joints | zoom (a body's limb ends or a hand's fingertips seen closer, profile/zoom_view.h)");
  cmd->add_option("--init", o->init, "start a fresh run from this model's matching parameters (e.g. a LocNet)");
  cmd->add_option("--steps", o->steps, "total optimisation steps")->check(CLI::PositiveNumber);
  cmd->add_option("--batch", o->batch, "batch size")->check(CLI::Range(1, 1024));
  cmd->add_option("--lr", o->learning_rate, "Adam learning rate")->check(CLI::PositiveNumber);
  cmd->add_option("--lr-final", o->lr_final, "bring the rate down to this along a half cosine, reached at --steps")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--lr-decay-start", o->lr_decay_start, "last step at --lr before the decay (default 0; give it when resuming)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--foreground-weight", o->foreground_weight, "loss weight 1 + w * target (0: plain MSE)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--seed", o->seed, "run seed of the training shapes");
  cmd->add_option("--ema", o->ema,
                  "decay per step of a moving average of the weights, saved as the model (0: none; e.g. 0.998)")
      ->check(CLI::Range(0.0, 0.99999));
  cmd->add_option("--sigma", o->sigma, "target Gaussians' standard deviation, heatmap pixels (128^2)")->check(CLI::Range(0.25, 16.0));
  cmd->add_option("--profile", *profile,
                  "input images (ablations): standard | innermost-ray | mean-longitude | mean-latitude (SUPPLE variants) | cartesian (P_xyz)");
  add_shape_share_options(cmd, o->shapes);
  cmd->add_option("--partial-scan-share", o->partial_scan_share,
                  "share of training shapes cut to what a depth camera sees from a random direction")
      ->capture_default_str()
      ->check(CLI::Range(kMinPartialScanShare, kMaxPartialScanShare));
  cmd->add_option("--validate-every", o->validate_every, "steps between validations")->check(CLI::PositiveNumber);
  cmd->add_option("--checkpoint-every", o->checkpoint_every, "steps between checkpoints")->check(CLI::PositiveNumber);
  cmd->add_option("--validation-shapes", o->validation_shapes, "size of the fixed validation set")->check(CLI::Range(1, 10000));
  cmd->add_option("--makehuman", o->makehuman, "MakeHuman data directory");
  cmd->add_option("--net-threads", o->net_threads, "threads of the network passes (the data thread comes on top)")->check(CLI::Range(1, 256));
  cmd->add_flag("--resume", o->resume, "continue from the checkpoint in the output directory");
  cmd->add_flag("-q,--quiet", [o](std::int64_t) { o->progress = false; }, "no progress bar");
  cmd->add_option("-o,--output", o->output, "model directory")->required();
  cmd->callback([o, category, profile] {
    o->category = parse_category(*category);
    o->profile = parse_profile_variant(*profile);
    // Keep freed tensor memory in the heap. By default glibc maps every block over 32 MiB
    // afresh, and the kernel zero-fills its pages again on every step (one batch of quadruped
    // targets is 52 MB): steps of the quadruped joints module ran 3.5x slower that way.
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
    const TrainSummary s = train(*o);
    std::cout << "trained " << o->module << " to step " << s.steps << ": loss " << s.first_loss << " -> " << s.last_loss
              << ", validation loss " << s.val_loss << ", joint error " << s.val_joint_error << ", joint counts "
              << 100 * s.val_count_accuracy << "% right, " << s.seconds << " s in total\n";
  });
}

}  // namespace supple::cli
