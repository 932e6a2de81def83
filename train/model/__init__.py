"""The learning side: networks (UNet generator, discriminator), the paper's losses, one G/D step,
devices/precision/DDP, checkpoints."""
