"""Training the learned embedding (PyTorch needed only inside the training modules)."""
